// The time series of a run (series_output.hpp): columns, probes and rows.
#include "perifrac/app/series_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "perifrac/app/front_probes.hpp"
#include "perifrac/comm/communicator.hpp"
#include "perifrac/core/exact_sum.hpp"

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
  declare_columns();
  std::vector<std::string> names;
  for (const ColumnGroup& group : groups_) names.insert(names.end(), group.names.begin(), group.names.end());
  writer_ = std::make_unique<SeriesWriter>(path, std::move(names));
}

template <int D>
void SeriesOutput<D>::declare_columns() {
  const Simulation<D>& sim = sim_;
  // 2D quantities are per the case's thickness already (volumes carry it).
  add_group({"step", "time", "kinetic_energy", "strain_energy", "external_work", "total_energy",
             "max_damage", "broken_bonds"},
            [&sim](const RowState& s, std::vector<double>& row) {
              row.insert(row.end(), {static_cast<double>(sim.step_index()), sim.time(), s.energy.kinetic,
                                     s.energy.strain, s.energy.external_work, s.energy.total(),
                                     sim.max_damage(), static_cast<double>(sim.broken_bond_halves() / 2)});
            });
  for (const auto& bc : sim.boundaries().boundaries())
    if (bc.has_constraint()) {
      std::vector<std::string> names;
      for (int d = 0; d < D; ++d) names.push_back(fmt::format("reaction_{}_{}", bc.name, kAxes[d]));
      add_group(std::move(names), [&sim, &bc](const RowState&, std::vector<double>& row) {
        const Vec<D> reaction = sim.reaction(bc);  // every rank's points
        for (int d = 0; d < D; ++d) row.push_back(reaction[d]);
      });
    }
  if (const auto* fluid = sim.fluid()) {
    add_group({"fluid_mass", "fluid_kinetic_energy", "fluid_potential_energy", "penetrations"},
              [&sim](const RowState&, std::vector<double>& row) {
                const FluidReport r = sim.fluid_report();
                row.insert(row.end(), {r.mass, r.kinetic, r.potential, static_cast<double>(r.penetrations)});
              });
    add_group(fluid->inflow_columns(),
              [fluid](const RowState&, std::vector<double>& row) { fluid->inflow_values(row); });
  }
  if (const auto* contact = sim.contact()) {  // contact: its energy and list, and the momentum it must conserve
    add_group({"contact_energy", "contact_pairs", "contact_min_distance", "contact_rebuilds"},
              [contact](const RowState& s, std::vector<double>& row) {
                row.insert(row.end(), {s.energy.contact, static_cast<double>(contact->last().pairs),
                                       contact->last().min_distance, static_cast<double>(contact->rebuilds())});
              });
    std::vector<std::string> names;
    for (int d = 0; d < D; ++d) names.push_back(fmt::format("momentum_{}", kAxes[d]));
    for (const auto& body : sim.body_summaries())
      for (int d = 0; d < D; ++d) names.push_back(fmt::format("{}_momentum_{}", body.name, kAxes[d]));
    add_group(std::move(names), [&sim](const RowState&, std::vector<double>& row) {
      // Exact sums over every rank's real points (rigid ones stand still): the same row for
      // any number of ranks. [0]: all bodies, then one per body, D components each.
      const auto& p = sim.points();
      const std::size_t groups = sim.body_summaries().size() + 1;
      std::vector<ExactSum> momentum(groups * D);
      for (std::size_t i = 0; i < sim.real_points(); ++i)
        for (int d = 0; d < D; ++d) {
          const double term = (p.density[i] * p.volume[i]) * p.velocity[i][d];
          momentum[d].add(term);
          momentum[(1 + static_cast<std::size_t>(p.body[i])) * D + d].add(term);
        }
      for (ExactSum& sum : momentum) {
        Communicator::world().sum(sum);
        row.push_back(sum.value());
      }
    });
  }
  if (const auto* crack = sim.crack_flow())
  {
    add_group({"crack_cells", "crack_volume", "crack_reach", "crack_fluid_reach"},
              [crack](const RowState&, std::vector<double>& row) {
                row.insert(row.end(), {static_cast<double>(crack->cells().cells.size()), crack->filled_volume(),
                                       crack->crack_reach(), crack->fluid_reach()});
              });
    if (!sim.is_static())  // the dynamic crack flow's mass balance, as volumes at p = 0
      add_group({"crack_inlet_pressure", "crack_inlet_opening", "crack_injected_volume", "crack_stored_volume",
                 "crack_compressed_volume"},
                [crack](const RowState&, std::vector<double>& row) {
                  row.insert(row.end(), {crack->inlet_pressure(), crack->inlet_opening(), crack->injected_volume(),
                                         crack->stored_volume(), crack->compressed_volume()});
                });
    // Fed by the fluid's points: crack_injected_volume is what they gave; how many cells they feed.
    if (sim.spec().coupling.crack_feed == CouplingSpec::CrackFeed::points)
      add_group({"crack_mouth_cells"}, [crack](const RowState&, std::vector<double>& row) {
        row.push_back(static_cast<double>(crack->mouth_cells()));
      });
  }
  for (const ProbeSpec& probe : sim.spec().probes) declare_probe(probe);
  if (sim.is_static())
    add_group({"residual", "relaxation_damping"}, [&sim](const RowState& s, std::vector<double>& row) {
      row.insert(row.end(), {s.residual, sim.relaxation_damping()});
    });
}

template <int D>
void SeriesOutput<D>::declare_probe(const ProbeSpec& spec) {
  const Simulation<D>& sim = sim_;
  const double delta = sim.spec().fluid_horizon();  // the fluid probes' kernel reach
  ProbeColumns probe;
  probe.field = spec.field;
  if (spec.field == "pressure" || spec.field == "fluid_front") {
    for (int d = 0; d < D; ++d) probe.at[d] = spec.point[d];
    probe.axis = spec.axis;
    probe.min_neighbours = spec.min_neighbours;
    probe.reversed = spec.reversed;
    if (spec.field == "pressure")
      add_group({spec.name + "_pressure", spec.name + "_support"},
                [&sim, probe, delta](const RowState&, std::vector<double>& row) {
                  const auto [p, support] =
                      probe_pressure(*sim.fluid(), probe.at, delta, sim.fluid()->full_support());
                  row.push_back(p);
                  row.push_back(support);
                });
    else
      add_group({fmt::format("{}_front_{}", spec.name, kAxes[spec.axis])},
                [&sim, probe, delta](const RowState&, std::vector<double>& row) {
                  row.push_back(probe_front(sim.fluid()->points(), probe.axis, probe.min_neighbours,
                                            delta, probe.reversed));
                });
    return;
  }
  if (spec.field == "damage_front") {
    for (int d = 0; d < D; ++d) probe.at[d] = spec.point[d];
    for (int d = 0; d < D; ++d) probe.direction[d] = spec.direction[d];
    probe.threshold = spec.threshold;
    add_group({spec.name + "_length"}, [&sim, probe](const RowState&, std::vector<double>& row) {
      row.push_back(Communicator::world().max(
          probe_damage_front(sim.points(), sim.real_points(), probe.at, probe.direction, probe.threshold)));
    });
    return;
  }
  // A point probe: the real point nearest to the probe's point in the reference
  // configuration, the first in the whole store's order among equals (on any rank count).
  const auto& points = sim.points();
  double best = 1e300;
  for (std::size_t i = 0; i < sim.real_points(); ++i) {
    double dist = 0;
    for (int d = 0; d < D; ++d) dist += std::pow(points.reference[i][d] - spec.point[d], 2);
    if (dist < best) {
      best = dist;
      probe.point = static_cast<Index>(i);
    }
  }
  const Communicator& comm = Communicator::world();
  const double nearest = comm.min(best);
  const double mine = best == nearest ? static_cast<double>(sim.serial_index(probe.point)) : 1e300;
  const bool here = mine == comm.min(mine);  // this rank holds the probe's point
  // Its values on every rank: the holder's, summed with the others' zeros.
  const auto shared = [here](std::size_t count, const auto& values_here, std::vector<double>& row) {
    std::vector<double> values = here ? values_here() : std::vector<double>(count, 0.0);
    Communicator::world().sum(values);
    row.insert(row.end(), values.begin(), values.end());
  };
  if (spec.field == "damage") {
    add_group({spec.name + "_damage"}, [&sim, probe, shared](const RowState&, std::vector<double>& row) {
      shared(1, [&] { return std::vector<double>{sim.points().damage[probe.point]}; }, row);
    });
    return;
  }
  const bool velocity = spec.field == "velocity";
  std::vector<std::string> names;
  for (int d = 0; d < D; ++d) names.push_back(fmt::format("{}_{}{}", spec.name, velocity ? 'v' : 'u', kAxes[d]));
  add_group(std::move(names), [&sim, probe, velocity, shared](const RowState&, std::vector<double>& row) {
    const auto& p = sim.points();
    shared(D, [&] {
      std::vector<double> values;
      for (int d = 0; d < D; ++d)
        values.push_back(velocity ? p.velocity[probe.point][d]
                                  : p.position[probe.point][d] - p.reference[probe.point][d]);
      return values;
    }, row);
  });
}

template <int D>
void SeriesOutput<D>::add_row(double residual) {
  RowState state;
  state.energy = sim_.energies();
  state.residual = residual;
  std::vector<double> row;
  for (const ColumnGroup& group : groups_) {
    const std::size_t before = row.size();
    group.append(state, row);
    if (row.size() - before != group.names.size())
      throw std::logic_error(fmt::format("series column group '{}' wrote {} values for {} columns",
                                         group.names.empty() ? "" : group.names.front(),
                                         row.size() - before, group.names.size()));
  }
  writer_->add_row(row);
}

template class SeriesOutput<2>;
template class SeriesOutput<3>;

}  // namespace perifrac
