#include "perifrac/fluid/fluid_timestep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace perifrac {

double fluid_time_step(const FluidMaterial& material, double dx, double v_max, double a_max) {
  double dt = material.cfl * dx / (material.c0 + std::max(v_max, 0.0));
  if (material.mu > 0) dt = std::min(dt, 0.125 * dx * dx * material.rho0 / material.mu);
  if (a_max > 0) dt = std::min(dt, 0.3 * std::sqrt(dx / a_max));
  return dt;
}

template <int D>
double max_acceleration(const FluidPoints<D>& points, const std::vector<Vec<D>>& force) {
  const long n = static_cast<long>(points.size());
  double a2 = 0;
#pragma omp parallel for schedule(static) reduction(max : a2)
  for (long i = 0; i < n; ++i) {
    const double rho = points.density[i];
    a2 = std::max(a2, force[i].squaredNorm() / (rho * rho));
  }
  return std::sqrt(a2);
}

template <int D>
double max_speed(const FluidPoints<D>& points) {
  const long n = static_cast<long>(points.size());
  double v2 = 0;
#pragma omp parallel for schedule(static) reduction(max : v2)
  for (long i = 0; i < n; ++i) v2 = std::max(v2, points.velocity[i].squaredNorm());
  return std::sqrt(v2);
}

template double max_acceleration<2>(const FluidPoints<2>&, const std::vector<Vec<2>>&);
template double max_acceleration<3>(const FluidPoints<3>&, const std::vector<Vec<3>>&);
template double max_speed<2>(const FluidPoints<2>&);
template double max_speed<3>(const FluidPoints<3>&);

}  // namespace perifrac
