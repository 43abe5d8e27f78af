#include "perifrac/fluid/fluid_influence.hpp"

#include <cmath>

namespace perifrac {

template <int D>
FluidReference fluid_reference(const FluidMaterial& m, double dx, double cell_volume) {
  const FluidInfluence w = make_fluid_influence(m, dx);
  // Integer lattice offsets k with |k| dx <= search radius.
  const double kmax = w.horizon / dx;
  const long reach = static_cast<long>(std::floor(kmax));
  const double kmax2 = kmax * kmax;
  double gamma = 0, trace = 0, distance = 0;
  long count = 0;
  Eigen::Matrix<long, D, 1> k = Eigen::Matrix<long, D, 1>::Constant(-reach);
  while (true) {
    const double k2 = static_cast<double>(k.squaredNorm());
    if (k2 > 0 && k2 <= kmax2) {
      const double r2 = k2 * dx * dx;
      const double om = w.from_r2(r2);
      gamma += om * cell_volume;
      trace += om * r2 * cell_volume;
      distance += std::sqrt(r2);
      ++count;
    }
    int d = 0;
    while (d < D && k[d] == reach) k[d++] = -reach;
    if (d == D) break;
    ++k[d];
  }
  FluidReference ref;
  ref.dx = dx;
  ref.cell_volume = cell_volume;
  ref.gamma0 = gamma;
  ref.m0 = trace / D;
  ref.mean_distance0 = count > 0 ? distance / static_cast<double>(count) : 0.0;
  return ref;
}

template <int D>
void compute_bond_weights(const std::vector<Vec<D>>& positions, const FluidFamily& family,
                          const FluidInfluence& influence, std::vector<double>& omega) {
  const long n = static_cast<long>(family.points());
  omega.resize(family.bonds());
  const Vec<D>* y = positions.data();
  const std::int64_t* offset = family.offset.data();
  const Index* partner = family.partner.data();
  double* out = omega.data();
  static_assert(sizeof(Vec<D>) == D * sizeof(double));
  const double* yc = reinterpret_cast<const double*>(y);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const Vec<D> yi = y[i];
    // Vectorised across bonds (exp_nonpositive has no calls). |Y|^2 with explicit fma so
    // that the vector body and the remainder round alike: omega_ij == omega_ji exactly.
#pragma omp simd
    for (std::int64_t k = offset[i]; k < offset[i + 1]; ++k) {
      const Index j = partner[k];
      double r2 = 0;
      for (int d = 0; d < D; ++d) {
        const double Y = yc[D * j + d] - yi[d];
        r2 = std::fma(Y, Y, r2);
      }
      out[k] = influence.from_r2(r2);
    }
  }
}

template FluidReference fluid_reference<2>(const FluidMaterial&, double, double);
template FluidReference fluid_reference<3>(const FluidMaterial&, double, double);
template void compute_bond_weights<2>(const std::vector<Vec<2>>&, const FluidFamily&,
                                      const FluidInfluence&, std::vector<double>&);
template void compute_bond_weights<3>(const std::vector<Vec<3>>&, const FluidFamily&,
                                      const FluidInfluence&, std::vector<double>&);

}  // namespace perifrac
