// A Simulation's global totals (simulation.hpp): the external power, the energies, the
// energy guard and the largest damage. Sums are exact (core/exact_sum.hpp) and reduced over
// the ranks, so every total is the same for any thread or rank count.
#include <fmt/format.h>

#include <algorithm>

#include "perifrac/app/simulation.hpp"
#include "perifrac/comm/communicator.hpp"
#include "perifrac/core/exact_sum.hpp"

namespace perifrac {

template <int D>
double Simulation<D>::external_power() const {
  // Power of everything but the bonds: loads on free components, support reactions
  // (minus the bond force) on held components.
  // An exact sum: the external work is the same for any order of the points or ranks.
  ExactSum power;
  const long n = static_cast<long>(points_.owned);
  for (long i = 0; i < n; ++i) {
    if (points_.flags[i] & kRigid) continue;
    for (int d = 0; d < D; ++d) {
      const double load = (points_.flags[i] & fixed_flag(d))
                              ? -points_.internal_force[i][d]
                              : points_.force[i][d] - points_.internal_force[i][d];
      power.add(load * points_.velocity[i][d] * points_.volume[i]);
    }
  }
  Communicator::world().sum(power);
  return power.value();
}

template <int D>
void Simulation<D>::check_energy_growth() const {
  ExactSum kinetic_sum, mass_sum;  // exact: every rank judges the same total
  const long n = static_cast<long>(points_.owned);
  for (long i = 0; i < n; ++i) {
    if (points_.flags[i] & kRigid) continue;
    const double m = points_.density[i] * points_.volume[i];
    kinetic_sum.add(0.5 * m * points_.velocity[i].squaredNorm());
    mass_sum.add(m);
  }
  Communicator::world().sum(kinetic_sum);
  Communicator::world().sum(mass_sum);
  const double kinetic = kinetic_sum.value(), mass = mass_sum.value();
  // Below the floor (every point at a millionth of a spacing per step) nothing is judged:
  // round-off while E0 + W is still zero.
  const double creep = 1e-6 * spec_.min_body_spacing() / dt_;
  const double available = std::max(0.0, initial_energy_ + external_work_);
  if (kinetic <= kEnergyGrowthLimit * available + 0.5 * mass * creep * creep) return;
  const std::string ratio =
      available > 0 ? fmt::format("{:.3g} x the energy it was given", kinetic / available)
                    : std::string("more than the energy it was given");
  throw NumericalError(step_, time_, -1,
                       fmt::format("the solid's kinetic energy {:.4g} J is {} (initial {:.4g} J + "
                                   "work done on it {:.4g} J): the time step is too large or the "
                                   "model went unstable",
                                   kinetic, ratio, initial_energy_, external_work_));
}

template <int D>
EnergyReport Simulation<D>::energies() const {
  EnergyReport report;
  const std::vector<double> w = strain_energy_density();
  ExactSum kinetic, strain;  // exact: the same totals for any number of ranks
  for (std::size_t i = 0; i < points_.owned; ++i) {
    const double mass = points_.density[i] * points_.volume[i];
    kinetic.add(0.5 * mass * points_.velocity[i].squaredNorm());
    strain.add(w[i] * points_.volume[i]);
  }
  Communicator::world().sum(kinetic);
  Communicator::world().sum(strain);
  report.kinetic = kinetic.value();
  report.strain = strain.value();
  report.external_work = external_work_;
  if (contact_) report.contact = contact_->energy(points_, bonds_);
  return report;
}

template <int D>
double Simulation<D>::max_damage() const {
  if (distributed()) return max_damage_;  // not collective: the progress line reads it
  double m = 0;
  for (std::size_t i = 0; i < points_.owned; ++i) m = std::max(m, points_.damage[i]);
  return m;
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace perifrac
