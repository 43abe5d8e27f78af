#include "perifrac/solid/crack_opening.hpp"

#include <Eigen/LU>
#include <cmath>

namespace perifrac {

template <int D>
Mat<D> intact_deformation_gradient(const PointStore<D>& points, const BondFamilies& bonds, Index i) {
  Mat<D> K = Mat<D>::Zero(), N = Mat<D>::Zero();
  double scale = 0;
  for (std::int64_t k = bonds.offset[i]; k < bonds.offset[i + 1]; ++k) {
    if (!bonds.intact[k]) continue;
    const Index j = bonds.partner[k];
    const Vec<D> xi = points.reference[j] - points.reference[i];
    const Vec<D> Y = points.position[j] - points.position[i];
    const double wv = bonds.weight[k] * points.volume[j];
    K.noalias() += (wv * xi) * xi.transpose();
    N.noalias() += (wv * Y) * xi.transpose();
    scale += wv * xi.squaredNorm();
  }
  // Singular (or nearly: a one-sided family along a line) -> identity.
  if (!(scale > 0) || std::abs(K.determinant()) <= 1e-8 * std::pow(scale / D, D)) return Mat<D>::Identity();
  return N * K.inverse();
}

template <int D>
std::vector<Mat<D>> intact_deformation_gradients(const PointStore<D>& points,
                                                 const BondFamilies& bonds,
                                                 const std::vector<std::uint8_t>* only) {
  const long n = static_cast<long>(points.owned);
  std::vector<Mat<D>> F(points.size(), Mat<D>::Identity());
#pragma omp parallel for schedule(dynamic, 1024)
  for (long i = 0; i < n; ++i) {
    if (only && !(*only)[i]) continue;
    F[i] = intact_deformation_gradient(points, bonds, static_cast<Index>(i));
  }
  return F;
}

template <int D>
CrackOpening<D> measure_crack_opening(const PointStore<D>& points, const BondFamilies& bonds,
                                      const BondFamilies& precrack_cut) {
  const long n = static_cast<long>(points.owned);
  CrackOpening<D> out;
  out.opening.assign(points.size(), 0.0);
  out.normal.assign(points.size(), Vec<D>::Zero());
  out.face.assign(points.size(), 0);
  const bool has_cut = has_precrack_lists(precrack_cut, points.owned);
  // F is needed only at the face points and their partners across: mark them first (a
  // serial scan; the gradients, the costly part, then cost in proportion to the crack).
  std::vector<std::uint8_t> needed(points.size(), 0);
  for (long i = 0; i < n; ++i) {
    auto mark = [&](Index j) {
      needed[i] = 1;
      needed[j] = 1;
    };
    for (std::int64_t k = bonds.offset[i]; k < bonds.offset[i + 1]; ++k)
      if (!bonds.intact[k]) mark(bonds.partner[k]);
    if (has_cut)
      for (std::int64_t k = precrack_cut.offset[i]; k < precrack_cut.offset[i + 1]; ++k)
        mark(precrack_cut.partner[k]);
  }
  out.gradient = intact_deformation_gradients(points, bonds, &needed);
  const std::vector<Mat<D>>& F = out.gradient;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    // Every broken bond of i: its families' and the precracks' cut shares.
    auto for_each_broken = [&](auto&& f) {
      for (std::int64_t k = bonds.offset[i]; k < bonds.offset[i + 1]; ++k)
        if (!bonds.intact[k]) f(bonds.partner[k], static_cast<double>(bonds.weight[k]));
      if (has_cut)
        for (std::int64_t k = precrack_cut.offset[i]; k < precrack_cut.offset[i + 1]; ++k)
          f(precrack_cut.partner[k], static_cast<double>(precrack_cut.weight[k]));
    };
    Vec<D> across = Vec<D>::Zero();
    double weight = 0;
    for_each_broken([&](Index j, double w) {
      const double wv = w * points.volume[j];
      across += wv * (points.reference[j] - points.reference[i]);
      weight += wv;
    });
    const double norm = across.norm();
    if (!(weight > 0) || !(norm > 0)) continue;
    const Vec<D> normal = across / norm;
    double jump = 0;
    for_each_broken([&](Index j, double w) {
      const Vec<D> xi = points.reference[j] - points.reference[i];
      const Vec<D> Y = points.position[j] - points.position[i];
      // A ghost's own F is not computed (it has no bonds): its owner's side is i's here.
      const Mat<D> mean_gradient =
          static_cast<std::size_t>(j) < points.owned ? Mat<D>(0.5 * (F[i] + F[j])) : F[i];
      jump += w * points.volume[j] * (Y - mean_gradient * xi).dot(normal);
    });
    out.opening[i] = jump / weight;
    out.normal[i] = normal;
    out.face[i] = 1;
  }
  return out;
}

template Mat<2> intact_deformation_gradient<2>(const PointStore<2>&, const BondFamilies&, Index);
template Mat<3> intact_deformation_gradient<3>(const PointStore<3>&, const BondFamilies&, Index);
template std::vector<Mat<2>> intact_deformation_gradients<2>(const PointStore<2>&, const BondFamilies&,
                                                             const std::vector<std::uint8_t>*);
template std::vector<Mat<3>> intact_deformation_gradients<3>(const PointStore<3>&, const BondFamilies&,
                                                             const std::vector<std::uint8_t>*);
template CrackOpening<2> measure_crack_opening<2>(const PointStore<2>&, const BondFamilies&,
                                                  const BondFamilies&);
template CrackOpening<3> measure_crack_opening<3>(const PointStore<3>&, const BondFamilies&,
                                                  const BondFamilies&);

}  // namespace perifrac
