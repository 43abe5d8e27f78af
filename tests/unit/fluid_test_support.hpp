#pragma once
// Fluid test fixtures shared by the fluid unit tests.
#include <cmath>
#include <random>

#include "perifrac/fluid/fluid_store.hpp"

namespace perifrac::testing {

// A block of side^D lattice points, spacing dx, each moved by up to `jitter` dx
// per component; mass rho0 dx^D, density rho0.
template <int D>
FluidPoints<D> lattice_block(int side, double dx, double jitter, unsigned seed, double rho0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter * dx, jitter * dx);
  FluidPoints<D> pts;
  long total = 1;
  for (int d = 0; d < D; ++d) total *= side;
  pts.resize(static_cast<std::size_t>(total));
  for (long k = 0; k < total; ++k) {
    long rest = k;
    for (int d = 0; d < D; ++d) {
      pts.position[k][d] = static_cast<double>(rest % side) * dx + u(rng);
      rest /= side;
    }
    pts.global_id[k] = k;
    pts.mass[k] = rho0 * std::pow(dx, D);
    pts.density[k] = rho0;
  }
  pts.update_volumes();
  return pts;
}

// True if the point's lattice site is more than `layers` dx from every face.
template <int D>
bool deep_inside(long k, int side, int layers) {
  for (int d = 0; d < D; ++d) {
    const long c = k % side;
    if (c < layers || c >= side - layers) return false;
    k /= side;
  }
  return true;
}

}  // namespace perifrac::testing
