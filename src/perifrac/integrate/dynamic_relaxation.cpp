#include "perifrac/integrate/dynamic_relaxation.hpp"

#include <algorithm>
#include <cmath>

#include "perifrac/comm/communicator.hpp"
#include "perifrac/core/exact_sum.hpp"

namespace perifrac {

namespace {

// A point that takes part in the relaxation (real, moving, with bonds or loads).
bool relaxes(std::uint8_t flags) { return !(flags & (kRigid | kFictitious)); }

}  // namespace

template <int D>
Residual static_residual(const PointStore<D>& points) {
  // Exact sums (core/exact_sum.hpp): the residual decides when the iterations stop, so it
  // must not depend on the thread count or, in a distributed run, on the ranks.
  ExactSum force2, load2;
  for (std::size_t i = 0; i < points.owned; ++i) {
    if (!relaxes(points.flags[i])) continue;
    const double v = points.volume[i];
    for (int d = 0; d < D; ++d) {
      if (points.flags[i] & fixed_flag(d)) {
        load2.add(std::pow(points.internal_force[i][d] * v, 2));  // the support's reaction
      } else {
        force2.add(std::pow(points.force[i][d] * v, 2));
        load2.add(std::pow((points.force[i][d] - points.internal_force[i][d]) * v, 2));
      }
    }
  }
  Communicator::world().sum(force2);
  Communicator::world().sum(load2);
  return {std::sqrt(force2.value()), std::sqrt(load2.value())};
}

double relative_residual(const Residual& r, double initial_force_norm) {
  if (r.reference > 0) return r.force_norm / r.reference;
  return initial_force_norm > 0 ? r.force_norm / initial_force_norm : 0.0;
}

template <int D>
DynamicRelaxation<D>::DynamicRelaxation(const std::vector<double>& stiffness, double safety) {
  lambda_.resize(stiffness.size());
  for (std::size_t i = 0; i < stiffness.size(); ++i)
    lambda_[i] = stiffness[i] > 0 ? stiffness[i] / (2 * safety * safety) : 0.0;
}

template <int D>
void DynamicRelaxation<D>::update_velocity(PointStore<D>& points) {
  const long n = static_cast<long>(points.owned);
  if (!started_) {
    previous_force_.assign(points.owned, Vec<D>::Zero());
    started_ = true;
    damping_ = 0;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      if (!relaxes(points.flags[i]) || lambda_[i] <= 0) continue;
      points.velocity[i] = points.force[i] / (2 * lambda_[i]);
      previous_force_[i] = points.force[i];
    }
    return;
  }
  // Local stiffness along the last step, K_ii = -(F^n - F^{n-1}) / (lambda V^{n-1/2}),
  // and its Rayleigh quotient with the displacement u^n: c = 2 sqrt(u K u / u u), the
  // critical damping of the lowest mode the iterate currently excites.
  // Exact sums (core/exact_sum.hpp): the damping is state, the same for any thread count
  // and any number of ranks.
  ExactSum numerator_sum, denominator_sum;
  for (long i = 0; i < n; ++i) {
    if (!relaxes(points.flags[i]) || lambda_[i] <= 0) continue;
    const Vec<D> u = points.position[i] - points.reference[i];
    for (int d = 0; d < D; ++d) {
      const double v = points.velocity[i][d];
      if (v == 0) continue;  // held, or not moving: no stiffness seen along this component
      const double k = -(points.force[i][d] - previous_force_[i][d]) / (lambda_[i] * v);
      numerator_sum.add(u[d] * k * u[d]);
      denominator_sum.add(u[d] * u[d]);
    }
  }
  Communicator::world().sum(numerator_sum);
  Communicator::world().sum(denominator_sum);
  const double numerator = numerator_sum.value(), denominator = denominator_sum.value();
  const double quotient = denominator > 0 ? numerator / denominator : 0.0;
  // A negative quotient (softening along the step) or an estimate beyond the stability
  // bound of the unit step (c = 2) falls back to the nearest admissible value.
  damping_ = quotient > 0 ? std::min(2.0, 2.0 * std::sqrt(quotient)) : 0.0;
  const double c = damping_;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (!relaxes(points.flags[i]) || lambda_[i] <= 0) continue;
    points.velocity[i] = ((2 - c) * points.velocity[i] + (2 / lambda_[i]) * points.force[i]) / (2 + c);
    previous_force_[i] = points.force[i];
  }
}

template Residual static_residual<2>(const PointStore<2>&);
template Residual static_residual<3>(const PointStore<3>&);
template class DynamicRelaxation<2>;
template class DynamicRelaxation<3>;

}  // namespace perifrac
