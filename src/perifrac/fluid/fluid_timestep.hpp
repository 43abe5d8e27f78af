#pragma once
// Explicit time-step estimate of the fluid (weakly compressible, after Morris 1997):
//   dt = min( cfl dx / (c0 + v_max),  0.125 dx^2 rho0 / mu,  0.3 sqrt(dx / |a|_max) )
// (the viscous term only when mu > 0, the acceleration term only when |a|_max > 0).
#include <vector>

#include "perifrac/fluid/fluid_store.hpp"

namespace perifrac {

double fluid_time_step(const FluidMaterial& material, double dx, double v_max, double a_max);

// max_i |force_i| / rho_i (force = force density, e.g. FluidFields::force).
template <int D>
double max_acceleration(const FluidPoints<D>& points, const std::vector<Vec<D>>& force);

// max_i |v_i|.
template <int D>
double max_speed(const FluidPoints<D>& points);

}  // namespace perifrac
