#pragma once
// The fluid's influence function (paper Eq. 4, Gaussian), evaluated from |Y|^2,
// and the full-support reference values used by the eigenvalue floor of M and by
// the free-surface test.
#include <cmath>
#include <cstdint>
#include <vector>

#include "perifrac/core/exp_nonpositive.hpp"
#include "perifrac/fluid/fluid_store.hpp"
#include "perifrac/neighbors/fluid_neighbors.hpp"

namespace perifrac {

struct FluidInfluence {
  double horizon = 1.0;     // family radius used by the neighbour list
  double inv_width2 = 1.0;  // 1 / (alpha delta)^2

  // omega(r) = exp(-(r / (alpha delta))^2), from r^2.
  double from_r2(double r2) const { return exp_nonpositive(-r2 * inv_width2); }
};

inline FluidInfluence make_fluid_influence(const FluidMaterial& m, double dx) {
  const double width = m.alpha * m.horizon(dx);
  return FluidInfluence{m.search_radius(dx), 1.0 / (width * width)};
}

// Values of a full (untruncated) family on the regular lattice of spacing dx
// (square in 2D, cubic in 3D), each neighbour of volume cell_volume (2D: dx^2
// times the thickness). Lattice sums over the offsets within the search radius,
// so they match what the kernels see at an interior point of a uniform lattice.
struct FluidReference {
  double dx = 0;
  double cell_volume = 0;
  double gamma0 = 0;  // sum omega V over the family (the point itself excluded), Eq. 26
  double m0 = 0;      // eigenvalue of the isotropic full-support M = (1/D) sum omega |xi|^2 V
  double mean_distance0 = 0;  // mean neighbour distance rbar of a full family
};

template <int D>
FluidReference fluid_reference(const FluidMaterial& m, double dx, double cell_volume);

// omega per bond, aligned with family.partner: omega(|y_j - y_i|).
template <int D>
void compute_bond_weights(const std::vector<Vec<D>>& positions, const FluidFamily& family,
                          const FluidInfluence& influence, std::vector<double>& omega);


}  // namespace perifrac
