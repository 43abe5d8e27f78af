// `perifrac check`: reads the case, builds it and prints what a run would hold (points,
// bonds, fluid, materials, time step, contact, memory) without running it; it rejects
// what `run` would reject before its first step.
#include <fmt/format.h>

#include <algorithm>
#include <cstddef>

#include "perifrac/app/commands.hpp"
#include "perifrac/app/exit_codes.hpp"
#include "perifrac/app/fracture_report.hpp"
#include "perifrac/app/frame_output.hpp"
#include "perifrac/app/memory_estimate.hpp"
#include "perifrac/app/simulation.hpp"

namespace perifrac {

namespace {

template <int D>
int check_dimension(const CaseSpec& spec, std::size_t max_memory) {
  Simulation<D> sim(spec, max_memory);
  // What the run's frames would reject (output.fields, the apertures' layers), `check`
  // rejects too, with the same message.
  FrameOutput<D>(sim, "", "").prepare();
  for (const std::string& warning : sim.setup_warnings())
    fmt::print(stderr, "perifrac: warning: {}\n", warning);
  fmt::print("case: {} ({}D{})\n", spec.file, D,
             D == 2 ? fmt::format(", plane strain, thickness {} m", spec.thickness) : "");
  fmt::print("spacing {:.6g} m, horizon {:.6g} m ({} x spacing)\n", spec.spacing, spec.horizon(),
             spec.horizon_factor);
  // Each body and the fluid at its own lattice (issue 18).
  for (std::size_t b = 0; b < sim.body_summaries().size(); ++b) {
    const auto& body = sim.body_summaries()[b];
    const BodySpec& given = spec.bodies[b];
    // Irregular bodies (docs/case-file.md): where their points come from.
    const std::string irregular =
        given.points ? fmt::format(", points of {}", given.points->path)
        : given.jitter_amplitude > 0
            ? fmt::format(", jitter {:.6g} x spacing (seed {})", given.jitter_amplitude, given.jitter_seed)
            : std::string();
    fmt::print("body {:<16} {:>10} points {:>12} bonds   spacing {:.6g} m, horizon {:.6g} m{}\n",
               body.name, body.points, body.bonds, body.spacing, body.horizon, irregular);
  }
  fmt::print("total            {:>10} points {:>12} bonds\n", sim.real_points(), sim.bond_pairs());
  if (const auto* fluid = sim.fluid()) {
    for (std::size_t f = 0; f < spec.fluids.size(); ++f)
      fmt::print("fluid {:<15} {:>10} points                spacing {:.6g} m, horizon {:.6g} m\n",
                 spec.fluids[f].name, fluid->points_of(static_cast<int>(f)), fluid->spacing(),
                 fluid->influence().horizon);
    fmt::print("fluid points     {:>10} ({} fluids, wall model {}), fluid dt {:.6g} s\n",
               fluid->points().size(), spec.fluids.size(),
               spec.coupling.wall_model == CouplingSpec::WallModel::adami ? "adami" : "paper",
               fluid->time_step());
    // With inflow `rate` the piston's speed is derived (Q / A): show it, and A, to the user.
    // With `pressure` the speed follows the buffer: show the reservoir and the first speed.
    for (const auto& inlet : fluid->inflow().inlets())
      if (inlet.reservoir_pressure)
        fmt::print("inflow of fluid {}: cross-section {:.6g} m^2, reservoir at {:.6g} Pa (pressure-"
                   "controlled: speed up to {:.6g} m/s while the buffer is at 0 Pa)\n",
                   inlet.name, inlet.area, *inlet.reservoir_pressure,
                   *inlet.reservoir_pressure / (fluid->material().rho0 * fluid->material().c0));
      else
        fmt::print("inflow of fluid {}: cross-section {:.6g} m^2, speed {:.6g} m/s, rate {:.6g} m^3/s\n",
                   inlet.name, inlet.area, inlet.speed, inlet.speed * inlet.area);
  }
  if (sim.points().size() > sim.real_points())
    fmt::print("mirror images    {:>10} points (symmetry planes)\n", sim.points().size() - sim.real_points());
  for (const auto& law : sim.laws())
    fmt::print("material {}: critical stretch {}\n", law.name, fracture_description(law));
  if (sim.is_static())
    fmt::print("solver static (adaptive dynamic relaxation): tolerance {:.3g}, at most {} iterations\n",
               spec.time.tolerance, spec.time.max_iterations);
  else
    fmt::print("stable dt {:.6g} s, dt {:.6g} s{}, {} steps\n", sim.stable_dt(), sim.dt(),
               sim.dt() > sim.stable_dt() ? " (EXCEEDS the stable step)" : "", sim.total_steps());
  if (spec.in_situ.enabled()) fmt::print("{}\n", in_situ_description(spec.in_situ, sim.dt(), spec.damping));
  if (const auto* contact = sim.contact())
    fmt::print("contact: distance {:.6g} m, skin {:.6g} m, stiffness {} x micromodulus, self-contact {}\n",
               contact->parameters().distance, contact->parameters().skin, spec.contact.stiffness,
               spec.contact.self_contact ? "on" : "off");
  const MemoryEstimate before = estimate_memory(spec, sim.lattice_plan());
  fmt::print("peak memory estimated before building {:.1f} MiB (bounding boxes filled: at most {:.0f} "
             "points), available {:.1f} MiB\n",
             before.bytes / 1048576.0, before.points, static_cast<double>(available_memory()) / 1048576.0);
  fmt::print("estimated memory {:.1f} MiB ({:.0f} bytes per point)\n",
             static_cast<double>(sim.memory_bytes()) / (1024.0 * 1024.0),
             static_cast<double>(sim.memory_bytes()) / std::max<double>(1, static_cast<double>(sim.points().size())));
  return 0;
}

}  // namespace

int check_command(const RunOptions& options) {
  return with_error_handling(options, [&](const CaseSpec& spec) {
    return spec.dimension == 2 ? check_dimension<2>(spec, options.max_memory)
                               : check_dimension<3>(spec, options.max_memory);
  });
}

}  // namespace perifrac
