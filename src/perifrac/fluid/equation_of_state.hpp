#pragma once
// Tait equation of state (paper Eq. 35, with rho0 in the prefactor as in Monaghan):
//   p(rho) = (rho0 c0^2 / n) ((rho / rho0)^n - 1) + p_b
// and its inverse rho(p). Header-only: called per point inside the loops.
#include <algorithm>
#include <cmath>

#include "perifrac/fluid/fluid_store.hpp"

namespace perifrac {

inline double tait_pressure(const FluidMaterial& m, double rho) {
  return m.tait_b() * (std::pow(rho / m.rho0, m.n) - 1.0) + m.p_b;
}

// Inverse of tait_pressure. Pressures below p_b - rho0 c0^2 / n (no real density)
// give rho = 0.
inline double tait_density(const FluidMaterial& m, double p) {
  const double base = 1.0 + (p - m.p_b) / m.tait_b();
  return m.rho0 * std::pow(std::max(base, 0.0), 1.0 / m.n);
}

// dp/drho = c(rho)^2 = c0^2 (rho/rho0)^(n-1): the local sound speed squared.
inline double tait_sound_speed2(const FluidMaterial& m, double rho) {
  return m.c0 * m.c0 * std::pow(rho / m.rho0, m.n - 1.0);
}

}  // namespace perifrac
