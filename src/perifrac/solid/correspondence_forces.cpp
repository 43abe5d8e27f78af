#include "perifrac/solid/correspondence_forces.hpp"

#include <cmath>

#include "perifrac/solid/bond_breaking.hpp"

namespace perifrac {

namespace {
// A shape tensor counts as singular when det K <= kSingularShape (tr K / D)^D, i.e. the
// intact bonds (nearly) lie on a line (2D) or a plane (3D): F is then undetermined
// and the point gets a zero force state. 1e-6 is a ratio of the smallest to the largest
// eigenvalue of about 2.5e-7 in 2D; a complete family has det K = (tr K / D)^D.
constexpr double kSingularShape = 1e-6;
}  // namespace

template <int D>
void CorrespondenceForces<D>::prepare(const PointStore<D>& points, const BondFamilies& bonds) {
  const long n = static_cast<long>(points.size());
  if (static_cast<long>(F_.size()) == n) return;
  F_.assign(n, Mat<D>::Identity());
  B_.assign(n, Mat<D>::Zero());
  g_.assign(n, 0.0);
  singular_.assign(n, 0);
  // Stabilisation scale c'_i = pmb_c <1/r0>, the influence-weighted mean of 1/|xi| over the
  // reference family, so that sum_j c'_i w V = sum_j (pmb_c w / r0) V: the PMB bond
  // stiffness of the family, spread evenly over its bonds (a per-point constant keeps
  // T_s = g w z the exact derivative of the energy (g/2) sum w |z|^2 V).
  scale_.assign(n, 0.0);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const MaterialLaw& law = laws_[points.material[i]];
    if (law.model != SolidModel::correspondence) continue;
    double weighted = 0, inverse_length = 0;
    for (std::int64_t k = bonds.offset[i]; k < bonds.offset[i + 1]; ++k) {
      const Index j = bonds.partner[k];
      const double wv = bonds.weight[k] * points.volume[j];
      weighted += wv;
      inverse_length += wv / bonds.length[k];
    }
    scale_[i] = weighted > 0 ? law.pmb_c * inverse_length / weighted : 0.0;
  }
}

template <int D>
long CorrespondenceForces<D>::state_pass(PointStore<D>& points, BondFamilies& bonds,
                                         bool allow_breaking,
                                         std::vector<std::uint8_t>& damage_dirty) {
  prepare(points, bonds);
  const long n = static_cast<long>(points.size());
  const auto* X = points.reference.data();
  const auto* y = points.position.data();
  const double* V = points.volume.data();
  const std::uint8_t* flags = points.flags.data();
  const float* in_situ = bonds.in_situ_stretch.empty() ? nullptr : bonds.in_situ_stretch.data();
  long broken = 0, singular = 0;
#pragma omp parallel for schedule(static) reduction(+ : broken, singular)
  for (long i = 0; i < n; ++i) {
    const MaterialLaw& law = laws_[points.material[i]];
    if (law.model != SolidModel::correspondence) continue;
    const std::int64_t begin = bonds.offset[i], end = bonds.offset[i + 1];
    if (begin == end) continue;  // fictitious (filled by copy_mirrors) or isolated
    const double s_c = allow_breaking ? law.critical_stretch : 0.0;
    Mat<D> K = Mat<D>::Zero(), N = Mat<D>::Zero();
    long broken_here = 0;
    for (std::int64_t k = begin; k < end; ++k) {
      if (!bonds.intact[k]) continue;
      const Index j = bonds.partner[k];
      const Vec<D> xi = X[j] - X[i];
      const Vec<D> Y = y[j] - y[i];
      const double r0 = bonds.length[k];
      const double e_fail = criterion_extension(Y.norm() - r0, r0, in_situ, k);
      if (bond_breaks(e_fail, r0, s_c, flags[i], flags[j])) {
        bonds.intact[k] = 0;
        ++broken_here;
        continue;
      }
      const double wv = bonds.weight[k] * V[j];
      K.noalias() += (wv * xi) * xi.transpose();
      N.noalias() += (wv * Y) * xi.transpose();
    }
    if (broken_here) damage_dirty[i] = 1;
    broken += broken_here;
    const double mean = K.trace() / D;
    if (!(K.determinant() > kSingularShape * std::pow(mean, D))) {
      singular_[i] = 1;
      ++singular;
      F_[i] = Mat<D>::Identity();
      B_[i] = Mat<D>::Zero();
      g_[i] = 0;
      points.dilatation[i] = 0;
      continue;
    }
    singular_[i] = 0;
    const Mat<D> K_inv = K.inverse();
    const Mat<D> F = N * K_inv;
    const double g = law.stabilization * scale_[i];
    F_[i] = F;
    B_[i] = first_piola<D>(law.stress_law, F) * K_inv - g * F;
    g_[i] = g;
    points.dilatation[i] = F.trace() - D;
  }
  singular_count_ = singular;
  return broken;
}

template <int D>
void CorrespondenceForces<D>::copy_mirrors(const std::vector<std::pair<Index, Index>>& mirrors,
                                           const std::vector<Vec<D>>& signs) {
  for (std::size_t k = 0; k < mirrors.size(); ++k) {
    const auto [image, root] = mirrors[k];
    const Mat<D> R = signs[k].asDiagonal();
    F_[image] = R * F_[root] * R;
    B_[image] = R * B_[root] * R;
    g_[image] = g_[root];
    singular_[image] = singular_[root];
    scale_[image] = scale_[root];
  }
}

template <int D>
void CorrespondenceForces<D>::force_pass(PointStore<D>& points, const BondFamilies& bonds) const {
  const long n = static_cast<long>(points.size());
  const auto* X = points.reference.data();
  const auto* y = points.position.data();
  const double* V = points.volume.data();
  // T_ij - T_ji = w [(A_i + A_j) xi + g_i (Y - F_i xi) + g_j (Y - F_j xi)]
  //             = w [(B_i + B_j) xi + (g_i + g_j) Y],  B = A - g F,  A = P K^-1.
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (laws_[points.material[i]].model != SolidModel::correspondence) continue;
    const std::int64_t begin = bonds.offset[i], end = bonds.offset[i + 1];
    if (begin == end) continue;
    Vec<D> f = Vec<D>::Zero();
    const Mat<D> B_i = B_[i];
    const double g_i = g_[i];
    for (std::int64_t k = begin; k < end; ++k) {
      if (!bonds.intact[k]) continue;
      const Index j = bonds.partner[k];
      const double wv = bonds.weight[k] * V[j];
      f.noalias() += wv * ((B_i + B_[j]) * (X[j] - X[i]) + (g_i + g_[j]) * (y[j] - y[i]));
    }
    points.internal_force[i] = f;
  }
}

template <int D>
void CorrespondenceForces<D>::energy_density(const PointStore<D>& points, const BondFamilies& bonds,
                                             std::vector<double>& out) const {
  const long n = static_cast<long>(points.size());
  const auto* X = points.reference.data();
  const auto* y = points.position.data();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const MaterialLaw& law = laws_[points.material[i]];
    if (law.model != SolidModel::correspondence) continue;
    const std::int64_t begin = bonds.offset[i], end = bonds.offset[i + 1];
    if (begin == end || singular_[i]) {
      out[i] = 0;
      continue;
    }
    double stabilisation = 0;
    for (std::int64_t k = begin; k < end; ++k) {
      if (!bonds.intact[k]) continue;
      const Index j = bonds.partner[k];
      const Vec<D> z = (y[j] - y[i]) - F_[i] * (X[j] - X[i]);
      stabilisation += bonds.weight[k] * points.volume[j] * z.squaredNorm();
    }
    out[i] = stress_energy_density<D>(law.stress_law, F_[i]) + 0.5 * g_[i] * stabilisation;
  }
}

template <int D>
Mat<D> CorrespondenceForces<D>::stress(Index i, const PointStore<D>& points) const {
  const MaterialLaw& law = laws_[points.material[i]];
  if (law.model != SolidModel::correspondence || singular_[i]) return Mat<D>::Zero();
  // Fictitious points hold the reflected F; the isotropic law commutes with reflections.
  return first_piola<D>(law.stress_law, F_[i]);
}

template <int D>
void CorrespondenceForces<D>::output_tensors(Index i, const PointStore<D>& points, double* F,
                                             double* P) const {
  if (!active()) {  // before the first compute()
    for (int k = 0; k < 9; ++k) F[k] = P[k] = 0.0;
    F[0] = F[4] = F[8] = 1.0;
    return;
  }
  const Mat<D> stress_i = stress(i, points);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      F[3 * a + b] = a < D && b < D ? F_[i](a, b) : (a == b ? 1.0 : 0.0);
      P[3 * a + b] = a < D && b < D ? stress_i(a, b) : 0.0;
    }
  if constexpr (D == 2) {
    const MaterialLaw& law = laws_[points.material[i]];
    if (law.model == SolidModel::correspondence && !singular_[i])
      P[8] = out_of_plane_stress(law.stress_law, F_[i]);
  }
}

template class CorrespondenceForces<2>;
template class CorrespondenceForces<3>;

}  // namespace perifrac
