// Drives a Simulation: output folder, frames, time series, probes, summary,
// and the mapping of errors to exit codes.
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <filesystem>
#include <utility>
#include <nlohmann/json.hpp>

#include "perifrac/app/aperture_output.hpp"
#include "perifrac/app/commands.hpp"
#include "perifrac/app/front_probes.hpp"
#include "perifrac/app/fracture_report.hpp"
#include "perifrac/app/progress.hpp"
#include "perifrac/app/run_status.hpp"
#include "perifrac/app/simulation.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/atomic_file.hpp"
#include "perifrac/io/case_reader.hpp"
#include "perifrac/io/series_writer.hpp"
#include "perifrac/io/vtu_writer.hpp"

namespace fs = std::filesystem;

namespace perifrac {

namespace {

const char* kAxes = "xyz";

template <int D>
struct ProbeColumns {
  std::string field;
  Index point = 0;
  Vec<D> at = Vec<D>::Zero();  // pressure probes: the probe's point
  int axis = 0;                // fluid_front
  long min_neighbours = 3;     // fluid_front
  bool reversed = false;       // fluid_front along -axis
  Vec<D> direction = Vec<D>::Zero();  // damage_front
  double threshold = 0.4;             // damage_front
};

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

template <int D>
class CaseRunner {
 public:
  CaseRunner(Simulation<D>& sim, std::string out_dir, std::string stem)
      : sim_(sim), out_(std::move(out_dir)), stem_(std::move(stem)),
        pvd_((fs::path(out_) / (stem_ + ".pvd")).string()) {}

  int run(const std::string& resolved_yaml);

 private:
  std::vector<std::string> series_columns();
  void add_series_row();
  void write_frame();
  FieldRegistry selected_fields() const;
  void write_summary(const std::string& status, const std::string& message, double wall);
  // time.solver static: relax until the residual is below the tolerance; true if it is.
  bool relax(long series_every, long frame_every, Progress& progress);
  double relative_residual();

  Simulation<D>& sim_;
  std::string out_;
  std::string stem_;
  PvdSeries pvd_;
  std::unique_ptr<SeriesWriter> series_;
  std::vector<ProbeColumns<D>> probes_;
  std::vector<ApertureOutput<D>> apertures_;
  long frames_ = 0;
  double residual_ = 0;           // static: relative residual of the current iterate
  double initial_force_norm_ = 0; // static: ||F|| at iteration 0 (fallback reference)
  bool converged_ = false;
};

template <int D>
std::vector<std::string> CaseRunner<D>::series_columns() {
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
    ProbeColumns<D> columns_of_probe;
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
void CaseRunner<D>::add_series_row() {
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
  if (sim_.is_static()) row.insert(row.end(), {residual_, sim_.relaxation_damping()});
  series_->add_row(row);
}

template <int D>
FieldRegistry CaseRunner<D>::selected_fields() const {
  FieldRegistry all = sim_.output_fields();
  const std::vector<std::string>& wanted = sim_.spec().output.fields;
  if (wanted.empty()) return all;
  FieldRegistry chosen;
  for (const std::string& name : wanted) {
    bool found = false;
    for (const OutputField& field : all.fields)
      if (field.name == name) {
        chosen.add(field);
        found = true;
      }
    if (!found) {
      std::string known;
      for (const OutputField& field : all.fields) known += (known.empty() ? "" : ", ") + field.name;
      throw InputError(sim_.spec().file, 0, 0, "output.fields",
                       "unknown output field '" + name + "' (fields: " + known + ")");
    }
  }
  return chosen;
}

template <int D>
void CaseRunner<D>::write_frame() {
  const auto& points = sim_.points();
  // Mirror images are not written: the frame shows the real body.
  const std::size_t count = sim_.real_points();
  std::vector<double> xyz(count * 3, 0.0);
  for (std::size_t i = 0; i < count; ++i)
    for (int d = 0; d < D; ++d) xyz[3 * i + d] = points.position[i][d];
  const std::string name = fmt::format("frames/{}_{:06d}.vtu", stem_, frames_++);
  write_vtu((fs::path(out_) / name).string(), static_cast<long>(count), xyz,
            selected_fields());
  pvd_.add(sim_.time(), name, 0);
  if (const auto* fluid = sim_.fluid()) {  // fluid points: a second file, part 1 of the timestep
    const auto& fp = fluid->points();
    std::vector<double> fxyz(fp.size() * 3, 0.0);
    for (std::size_t i = 0; i < fp.size(); ++i)
      for (int d = 0; d < D; ++d) fxyz[3 * i + d] = fp.position[i][d];
    const std::string fname = fmt::format("frames/{}_fluid_{:06d}.vtu", stem_, frames_ - 1);
    write_vtu((fs::path(out_) / fname).string(), static_cast<long>(fp.size()), fxyz,
              fluid->output_fields());
    pvd_.add(sim_.time(), fname, 1);
  }
  for (const auto& aperture : apertures_)  // the state of the latest frame
    write_file_atomically((fs::path(out_) / ("aperture_" + aperture.name() + ".csv")).string(),
                          aperture.csv(points, sim_.step_index(), sim_.time()));
}

template <int D>
void CaseRunner<D>::write_summary(const std::string& status, const std::string& message,
                                  double wall) {
  nlohmann::json summary;
  summary["status"] = status;
  if (!message.empty()) summary["message"] = message;
  summary["dimension"] = D;
  summary["points"] = sim_.real_points();
  summary["mirror_points"] = sim_.points().size() - sim_.real_points();
  summary["bonds"] = sim_.bond_pairs();
  summary["steps"] = sim_.step_index();
  summary["dt"] = sim_.dt();
  summary["stable_dt"] = sim_.stable_dt();
  summary["time"] = sim_.time();
  summary["horizon"] = sim_.spec().horizon();
  summary["wall_seconds"] = wall;
  summary["threads"] = omp_get_max_threads();
  summary["point_steps_per_second"] =
      wall > 0 ? static_cast<double>(sim_.real_points()) * static_cast<double>(sim_.step_index()) / wall
               : 0.0;
  summary["memory_bytes"] = sim_.memory_bytes();
  if (const auto* fluid = sim_.fluid()) {
    summary["fluid_points"] = fluid->points().size();
    summary["fluid_dt"] = fluid->time_step();
  }
  summary["solver"] = sim_.is_static() ? "static" : "dynamic";
  if (sim_.is_static()) {
    summary["iterations"] = sim_.step_index();
    summary["residual"] = residual_;
    summary["tolerance"] = sim_.spec().time.tolerance;
    summary["converged"] = converged_;
  }
  summary["materials"] = fracture_json(sim_.laws());
  summary["max_damage"] = sim_.max_damage();
  summary["broken_bonds"] = sim_.broken_bond_halves() / 2;
  if (const auto* contact = sim_.contact())
    summary["contact"] = {{"rebuilds", contact->rebuilds()},
                          {"candidate_pairs", contact->list().pairs()},
                          {"max_pairs", contact->max_pairs_seen()},
                          {"min_distance", contact->min_distance_seen()},
                          {"distance", contact->parameters().distance},
                          {"skin", contact->parameters().skin}};
  summary["frames"] = frames_;
  nlohmann::json bodies = nlohmann::json::array();
  for (const auto& body : sim_.body_summaries())
    bodies.push_back({{"name", body.name}, {"points", body.points}, {"bonds", body.bonds}});
  summary["bodies"] = bodies;
  write_file_atomically((fs::path(out_) / "summary.json").string(), summary.dump(2) + "\n");
}

template <int D>
double CaseRunner<D>::relative_residual() {
  const Residual r = sim_.residual();
  if (sim_.step_index() == 0) initial_force_norm_ = r.force_norm;
  return perifrac::relative_residual(r, initial_force_norm_);
}

template <int D>
bool CaseRunner<D>::relax(long series_every, long frame_every, Progress& progress) {
  const long limit = sim_.spec().time.max_iterations;
  const double tolerance = sim_.spec().time.tolerance;
  const long log_every = std::max(1L, limit / 20);
  auto log = [&](const char* what) {
    fmt::print(stderr, "perifrac: {} {}, residual {:.3e} (tolerance {:.1e}), damping {:.3g}, wall {:.1f} s\n",
               what, sim_.step_index(), residual_, tolerance, sim_.relaxation_damping(),
               progress.elapsed_seconds());
  };
  residual_ = relative_residual();
  converged_ = residual_ <= tolerance;
  write_frame();
  add_series_row();
  while (!converged_ && sim_.step_index() < limit) {
    sim_.relax_step();
    residual_ = relative_residual();
    converged_ = residual_ <= tolerance;
    const long it = sim_.step_index();
    const bool last = converged_ || it == limit;
    if (it % series_every == 0 || last) add_series_row();
    if (it % frame_every == 0 || last) {
      write_frame();
      series_->flush();
    }
    if (it % log_every == 0 && !last) log("iteration");
  }
  log(converged_ ? "converged at iteration" : "NOT converged after iteration");
  return converged_;
}

template <int D>
int CaseRunner<D>::run(const std::string& resolved_yaml) {
  (void)selected_fields();  // an unknown field name is bad input: fail before writing anything
  for (const ApertureSpec& aperture : sim_.spec().apertures)  // bad input too: before writing
    apertures_.emplace_back(sim_.spec(), aperture, sim_.points(), sim_.real_points());
  fs::create_directories(fs::path(out_) / "frames");
  write_file_atomically((fs::path(out_) / "case.resolved.yaml").string(), resolved_yaml);
  const OutputSpec& output = sim_.spec().output;
  const long total = sim_.total_steps();
  // max(1, .): with time.steps 0 the loop never runs, but no interval may be 0.
  const long frame_every = output.frame_every > 0 ? output.frame_every : std::max(1L, total);
  long series_every = output.series_every > 0 ? output.series_every : frame_every;
  if (output.series_every == 0 && output.frame_every == 0) series_every = std::max(1L, total / 200);
  series_ = std::make_unique<SeriesWriter>((fs::path(out_) / "series.csv").string(), series_columns());

  if (!sim_.is_static() && sim_.dt() > sim_.stable_dt())
    fmt::print(stderr, "perifrac: warning: dt = {:.4g} s exceeds the estimated stable step {:.4g} s\n",
               sim_.dt(), sim_.stable_dt());
  if (sim_.is_static())
    fmt::print(stderr, "perifrac: {} points, {} bonds, static (adaptive dynamic relaxation, tolerance "
               "{:.1e}, at most {} iterations), {} threads -> {}\n",
               sim_.real_points(), sim_.bond_pairs(), sim_.spec().time.tolerance, total,
               omp_get_max_threads(), out_);
  else
    fmt::print(stderr, "perifrac: {} points, {} bonds, dt = {:.4g} s, {} steps, {} threads -> {}\n",
               sim_.real_points(), sim_.bond_pairs(), sim_.dt(), total, omp_get_max_threads(), out_);
  if (const auto* fluid = sim_.fluid())
    fmt::print(stderr, "perifrac: {} fluid points, fluid dt {:.4g} s\n", fluid->points().size(),
               fluid->time_step());
  for (const auto& law : sim_.laws())
    if (law.critical_stretch > 0)
      fmt::print(stderr, "perifrac: material {}: critical stretch {}\n", law.name, fracture_description(law));
  Progress progress(total, stderr, [this] { return run_status(sim_); });
  try {
    sim_.initialise();
    if (sim_.is_static()) {
      const bool converged = relax(series_every, frame_every, progress);
      series_->flush();
      write_summary(converged ? "completed" : "not_converged",
                    converged ? "" : "residual above the tolerance at max_iterations",
                    progress.elapsed_seconds());
      return converged ? 0 : 4;
    }
    write_frame();
    add_series_row();
    while (sim_.step_index() < total) {
      sim_.step();
      const long step = sim_.step_index();
      if (step % series_every == 0 || step == total) add_series_row();
      if (step % frame_every == 0 || step == total) {
        write_frame();
        series_->flush();
      }
      progress.update(step, sim_.time());
    }
  } catch (const NumericalError& error) {
    fmt::print(stderr, "\nperifrac: error: {}\n", error.what());
    series_->flush();
    write_summary("failed", error.what(), progress.elapsed_seconds());
    return 3;
  }
  progress.finish(sim_.step_index(), sim_.time());
  if (const auto* contact = sim_.contact())
    fmt::print(stderr, "perifrac: contact: {} list rebuilds, at most {} pairs in contact, min distance "
               "{:.4g} dx (contact distance {:.4g} dx)\n",
               contact->rebuilds(), contact->max_pairs_seen(),
               contact->min_distance_seen() / sim_.spec().spacing,
               contact->parameters().distance / sim_.spec().spacing);
  series_->flush();
  write_summary("completed", "", progress.elapsed_seconds());
  return 0;
}

std::string default_output_dir(const std::string& case_path) {
  const fs::path path(case_path);
  return (path.parent_path() / path.stem()).string();
}

template <int D>
int run_dimension(const CaseSpec& spec, const RunOptions& options) {
  Simulation<D> sim(spec);
  const std::string out = options.output_dir.empty() ? default_output_dir(options.case_path)
                                                     : options.output_dir;
  CaseRunner<D> runner(sim, out, fs::path(options.case_path).stem().string());
  return runner.run(resolved_case_yaml(spec));
}

template <int D>
int check_dimension(const CaseSpec& spec) {
  Simulation<D> sim(spec);
  fmt::print("case: {} ({}D{})\n", spec.file, D,
             D == 2 ? fmt::format(", plane strain, thickness {} m", spec.thickness) : "");
  fmt::print("spacing {:.6g} m, horizon {:.6g} m ({} x spacing)\n", spec.spacing, spec.horizon(),
             spec.horizon_factor);
  for (const auto& body : sim.body_summaries())
    fmt::print("body {:<16} {:>10} points {:>12} bonds\n", body.name, body.points, body.bonds);
  fmt::print("total            {:>10} points {:>12} bonds\n", sim.real_points(), sim.bond_pairs());
  if (const auto* fluid = sim.fluid())
    fmt::print("fluid points     {:>10} ({} fluids, wall model {}), fluid dt {:.6g} s\n",
               fluid->points().size(), spec.fluids.size(),
               spec.coupling.wall_model == CouplingSpec::WallModel::adami ? "adami" : "paper",
               fluid->time_step());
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
  if (const auto* contact = sim.contact())
    fmt::print("contact: distance {:.6g} m, skin {:.6g} m, stiffness {} x micromodulus, self-contact {}\n",
               contact->parameters().distance, contact->parameters().skin, spec.contact.stiffness,
               spec.contact.self_contact ? "on" : "off");
  fmt::print("estimated memory {:.1f} MiB ({:.0f} bytes per point)\n",
             static_cast<double>(sim.memory_bytes()) / (1024.0 * 1024.0),
             static_cast<double>(sim.memory_bytes()) / std::max<double>(1, static_cast<double>(sim.points().size())));
  return 0;
}

template <typename Body>
int with_error_handling(const RunOptions& options, Body&& body) {
  try {
    if (options.threads > 0) omp_set_num_threads(options.threads);
    const CaseSpec spec = read_case(options.case_path, options.overrides, options.unsets);
    return body(spec);
  } catch (const InputError& error) {
    fmt::print(stderr, "{}\n", error.what());
    return 2;
  } catch (const NumericalError& error) {
    fmt::print(stderr, "perifrac: error: {}\n", error.what());
    return 3;
  } catch (const std::exception& error) {
    fmt::print(stderr, "perifrac: error: {}\n", error.what());
    return 1;
  }
}

}  // namespace

int run_command(const RunOptions& options) {
  return with_error_handling(options, [&](const CaseSpec& spec) {
    return spec.dimension == 2 ? run_dimension<2>(spec, options) : run_dimension<3>(spec, options);
  });
}

int check_command(const RunOptions& options) {
  return with_error_handling(options, [&](const CaseSpec& spec) {
    return spec.dimension == 2 ? check_dimension<2>(spec) : check_dimension<3>(spec);
  });
}

}  // namespace perifrac
