// The time series of a run (series_output.hpp): columns, probes and rows.
#include "perifrac/app/series_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "perifrac/app/front_probes.hpp"

namespace perifrac {

namespace {

const char* kAxes = "xyz";

// Kernel-averaged fluid pressure at x (docs/case-file.md, probes): the Shepard average
// sum w V p / sum w V over the fluid points within the horizon delta of x, with the
// fluid's influence function w. Returns {pressure, support}, support = sum w V over the
// full-lattice value (1 inside the fluid, 0 where no fluid is within delta: then p = 0).
template <int D>
std::pair<double, double> probe_pressure(const FluidSystem<D>& fluid, const Vec<D>& x,
                                         double delta, double full_support) {
  const FluidPoints<D>& fp = fluid.points();
  const FluidInfluence influence = make_fluid_influence(fluid.material(), fluid.spacing());
  double num = 0, den = 0;
  const double delta2 = delta * delta;
  for (std::size_t i = 0; i < fp.size(); ++i) {
    const double r2 = (fp.position[i] - x).squaredNorm();
    if (r2 > delta2) continue;
    const double w = influence.from_r2(r2) * fp.volume[i];
    num += w * fp.pressure[i];
    den += w;
  }
  return {den > 0 ? num / den : 0.0, full_support > 0 ? den / full_support : 0.0};
}

// The fluid front along `axis`: the largest coordinate of a fluid point that has at
// least `min_neighbours` other fluid points within delta (isolated droplets and
// splashes do not count). Candidates are tried from the largest coordinate down, so
// this costs O(k N) for the k points tried. Without any such point: the largest
// coordinate of any fluid point (0 if there is no fluid).
template <int D>
double probe_front(const FluidPoints<D>& fp, int axis, long min_neighbours, double delta,
                   bool reversed) {
  const std::size_t n = fp.size();
  if (n == 0) return 0.0;
  std::vector<Index> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<Index>(i);
  const double sign = reversed ? -1.0 : 1.0;  // reversed: the smallest coordinate first
  std::sort(order.begin(), order.end(), [&](Index a, Index b) {
    return sign * fp.position[a][axis] > sign * fp.position[b][axis];
  });
  const double delta2 = delta * delta;
  for (const Index i : order) {
    long count = 0;
    for (std::size_t j = 0; j < n && count < min_neighbours; ++j)
      if (j != static_cast<std::size_t>(i) && (fp.position[j] - fp.position[i]).squaredNorm() <= delta2)
        ++count;
    if (count >= min_neighbours) return fp.position[i][axis];
  }
  return fp.position[order[0]][axis];
}

}  // namespace

template <int D>
SeriesOutput<D>::SeriesOutput(const Simulation<D>& sim, const std::string& path) : sim_(sim) {
  std::vector<std::string> names = columns();  // fills probes_
  writer_ = std::make_unique<SeriesWriter>(path, std::move(names));
}

template <int D>
std::vector<std::string> SeriesOutput<D>::columns() {
  std::vector<std::string> columns = {"step",        "time",           "kinetic_energy",
                                      "strain_energy", "external_work", "total_energy",
                                      "max_damage",  "broken_bonds"};
  for (const auto& bc : sim_.boundaries().boundaries())
    if (bc.has_constraint())
      for (int d = 0; d < D; ++d) columns.push_back(fmt::format("reaction_{}_{}", bc.name, kAxes[d]));
  if (sim_.fluid()) {
    for (const char* c : {"fluid_mass", "fluid_kinetic_energy", "fluid_potential_energy", "penetrations"})
      columns.push_back(c);
    for (const std::string& c : sim_.fluid()->inflow_columns()) columns.push_back(c);
  }
  if (sim_.contact()) {  // contact: its energy and list, and the momentum it must conserve
    for (const char* c : {"contact_energy", "contact_pairs", "contact_min_distance", "contact_rebuilds"})
      columns.push_back(c);
    for (int d = 0; d < D; ++d) columns.push_back(fmt::format("momentum_{}", kAxes[d]));
    for (const auto& body : sim_.body_summaries())
      for (int d = 0; d < D; ++d) columns.push_back(fmt::format("{}_momentum_{}", body.name, kAxes[d]));
  }
  const auto& points = sim_.points();
  for (const ProbeSpec& probe : sim_.spec().probes) {
    ProbeColumns columns_of_probe;
    columns_of_probe.field = probe.field;
    if (probe.field == "pressure" || probe.field == "fluid_front") {
      for (int d = 0; d < D; ++d) columns_of_probe.at[d] = probe.point[d];
      columns_of_probe.axis = probe.axis;
      columns_of_probe.min_neighbours = probe.min_neighbours;
      columns_of_probe.reversed = probe.reversed;
      if (probe.field == "pressure") {
        columns.push_back(probe.name + "_pressure");
        columns.push_back(probe.name + "_support");
      } else {
        columns.push_back(fmt::format("{}_front_{}", probe.name, kAxes[probe.axis]));
      }
      probes_.push_back(columns_of_probe);
      continue;
    }
    if (probe.field == "damage_front") {
      for (int d = 0; d < D; ++d) columns_of_probe.at[d] = probe.point[d];
      for (int d = 0; d < D; ++d) columns_of_probe.direction[d] = probe.direction[d];
      columns_of_probe.threshold = probe.threshold;
      columns.push_back(probe.name + "_length");
      probes_.push_back(columns_of_probe);
      continue;
    }
    double best = 1e300;
    for (std::size_t i = 0; i < sim_.real_points(); ++i) {
      double dist = 0;
      for (int d = 0; d < D; ++d) dist += std::pow(points.reference[i][d] - probe.point[d], 2);
      if (dist < best) {
        best = dist;
        columns_of_probe.point = static_cast<Index>(i);
      }
    }
    if (probe.field == "damage") {
      columns.push_back(probe.name + "_damage");
    } else {
      const char prefix = probe.field == "velocity" ? 'v' : 'u';
      for (int d = 0; d < D; ++d) columns.push_back(fmt::format("{}_{}{}", probe.name, prefix, kAxes[d]));
    }
    probes_.push_back(columns_of_probe);
  }
  if (sim_.is_static())
    for (const char* c : {"residual", "relaxation_damping"}) columns.push_back(c);
  return columns;
}

template <int D>
void SeriesOutput<D>::add_row(double residual) {
  const EnergyReport energy = sim_.energies();
  // 2D quantities are per the case's thickness already (volumes carry it).
  std::vector<double> row = {static_cast<double>(sim_.step_index()), sim_.time(), energy.kinetic,
                             energy.strain, energy.external_work, energy.total(), sim_.max_damage(),
                             static_cast<double>(sim_.broken_bond_halves() / 2)};
  for (const auto& bc : sim_.boundaries().boundaries())
    if (bc.has_constraint()) {
      const Vec<D> reaction = sim_.boundaries().reaction(bc, sim_.points());
      for (int d = 0; d < D; ++d) row.push_back(reaction[d]);
    }
  if (const auto* fluid = sim_.fluid()) {
    const FluidReport r = sim_.fluid_report();
    row.insert(row.end(), {r.mass, r.kinetic, r.potential, static_cast<double>(r.penetrations)});
    fluid->inflow_values(row);
  }
  if (const auto* contact = sim_.contact()) {
    row.insert(row.end(), {energy.contact, static_cast<double>(contact->last().pairs),
                           contact->last().min_distance, static_cast<double>(contact->rebuilds())});
    const auto& p = sim_.points();
    std::vector<Vec<D>> momentum(sim_.body_summaries().size() + 1, Vec<D>::Zero());
    for (std::size_t i = 0; i < sim_.real_points(); ++i)  // real points; rigid ones stand still
      momentum[1 + p.body[i]] += (p.density[i] * p.volume[i]) * p.velocity[i];
    for (std::size_t b = 1; b < momentum.size(); ++b) momentum[0] += momentum[b];
    for (const auto& m : momentum)
      for (int d = 0; d < D; ++d) row.push_back(m[d]);
  }
  const auto& points = sim_.points();
  const double delta = sim_.spec().horizon();
  for (const auto& probe : probes_) {
    if (probe.field == "pressure") {
      const auto [p, support] =
          probe_pressure(*sim_.fluid(), probe.at, delta, sim_.fluid()->full_support());
      row.push_back(p);
      row.push_back(support);
    } else if (probe.field == "fluid_front") {
      row.push_back(
          probe_front(sim_.fluid()->points(), probe.axis, probe.min_neighbours, delta, probe.reversed));
    } else if (probe.field == "damage_front") {
      row.push_back(probe_damage_front(points, sim_.real_points(), probe.at, probe.direction,
                                       probe.threshold));
    } else if (probe.field == "damage") {
      row.push_back(points.damage[probe.point]);
    } else {
      for (int d = 0; d < D; ++d)
        row.push_back(probe.field == "velocity"
                          ? points.velocity[probe.point][d]
                          : points.position[probe.point][d] - points.reference[probe.point][d]);
    }
  }
  if (sim_.is_static()) row.insert(row.end(), {residual, sim_.relaxation_damping()});
  writer_->add_row(row);
}

template class SeriesOutput<2>;
template class SeriesOutput<3>;

}  // namespace perifrac
