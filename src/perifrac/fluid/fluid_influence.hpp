#pragma once
// The fluid's influence function (paper Eq. 4, Gaussian), evaluated from |Y|^2,
// and the full-support reference values used by the eigenvalue floor of M and by
// the free-surface test.
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "perifrac/fluid/fluid_store.hpp"
#include "perifrac/neighbors/fluid_neighbors.hpp"

namespace perifrac {

// exp(x) for x <= 0 (0 below -708), to about 1 ulp, written without calls or branches so
// that the bond loops that evaluate it vectorise (glibc's exp is a scalar call: it was a
// tenth of a 3D fluid step). Explicit fma everywhere: the same rounding in the vector
// body and a scalar remainder, so omega(r_ij) == omega(r_ji) bit for bit.
inline double exp_nonpositive(double x) {
  constexpr double log2e = 0x1.71547652b82fep0;
  constexpr double ln2_hi = 0x1.62e42fefa39efp-1, ln2_lo = 0x1.abc9e3b39803fp-56;
  constexpr double shifter = 0x1.8p52;  // adding it rounds to an integer
  const double xc = x < -708.0 ? -708.0 : x;
  const double k = std::fma(xc, log2e, shifter) - shifter;  // nearest integer to x / ln 2
  const double r = std::fma(-k, ln2_lo, std::fma(-k, ln2_hi, xc));  // |r| <= ln2 / 2
  // Taylor series to r^13 (remainder below 2e-17 relative on |r| <= ln2 / 2).
  double p = 1.0 / 6227020800.0;
  p = std::fma(p, r, 1.0 / 479001600.0);
  p = std::fma(p, r, 1.0 / 39916800.0);
  p = std::fma(p, r, 1.0 / 3628800.0);
  p = std::fma(p, r, 1.0 / 362880.0);
  p = std::fma(p, r, 1.0 / 40320.0);
  p = std::fma(p, r, 1.0 / 5040.0);
  p = std::fma(p, r, 1.0 / 720.0);
  p = std::fma(p, r, 1.0 / 120.0);
  p = std::fma(p, r, 1.0 / 24.0);
  p = std::fma(p, r, 1.0 / 6.0);
  p = std::fma(p, r, 0.5);
  p = std::fma(p, r, 1.0);
  p = std::fma(p, r, 1.0);
  const double scale = std::bit_cast<double>((static_cast<std::int64_t>(k) + 1023) << 52);
  return x < -708.0 ? 0.0 : p * scale;
}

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
