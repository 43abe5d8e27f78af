// `perifrac run`: drives a Simulation through its steps (dynamic) or iterations (static)
// and writes the output folder: the resolved case, frames (frame_output.hpp), the time
// series (series_output.hpp) and summary.json (run_summary.hpp). Exit codes:
// exit_codes.hpp.
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <utility>

#include "perifrac/app/commands.hpp"
#include "perifrac/app/exit_codes.hpp"
#include "perifrac/app/fracture_report.hpp"
#include "perifrac/app/frame_output.hpp"
#include "perifrac/app/progress.hpp"
#include "perifrac/app/run_status.hpp"
#include "perifrac/app/run_summary.hpp"
#include "perifrac/app/series_output.hpp"
#include "perifrac/app/simulation.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/atomic_file.hpp"
#include "perifrac/io/case_reader.hpp"

namespace fs = std::filesystem;

namespace perifrac {

namespace {

template <int D>
class CaseRunner {
 public:
  CaseRunner(Simulation<D>& sim, std::string out_dir, std::string stem)
      : sim_(sim), out_(std::move(out_dir)), frames_(sim, out_, std::move(stem)) {}

  int run(const std::string& resolved_yaml);

 private:
  void write_summary(const std::string& status, const std::string& message, double wall) {
    write_run_summary(sim_, out_, {status, message, wall, frames_.frames(), residual_, converged_});
  }
  // time.solver static: relax until the residual is below the tolerance; true if it is.
  bool relax(long series_every, long frame_every, Progress& progress);
  double relative_residual();

  Simulation<D>& sim_;
  std::string out_;
  FrameOutput<D> frames_;
  std::unique_ptr<SeriesOutput<D>> series_;
  double residual_ = 0;           // static: relative residual of the current iterate
  double initial_force_norm_ = 0; // static: ||F|| at iteration 0 (fallback reference)
  bool converged_ = false;
};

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
  frames_.write();
  series_->add_row(residual_);
  while (!converged_ && sim_.step_index() < limit) {
    sim_.relax_step();
    residual_ = relative_residual();
    converged_ = residual_ <= tolerance;
    const long it = sim_.step_index();
    const bool last = converged_ || it == limit;
    if (it % series_every == 0 || last) series_->add_row(residual_);
    if (it % frame_every == 0 || last) {
      frames_.write();
      series_->flush();
    }
    if (it % log_every == 0 && !last) log("iteration");
  }
  log(converged_ ? "converged at iteration" : "NOT converged after iteration");
  return converged_;
}

template <int D>
int CaseRunner<D>::run(const std::string& resolved_yaml) {
  frames_.prepare();  // bad input (output.fields, apertures): fails before writing anything
  fs::create_directories(fs::path(out_) / "frames");
  write_file_atomically((fs::path(out_) / "case.resolved.yaml").string(), resolved_yaml);
  const OutputSpec& output = sim_.spec().output;
  const long total = sim_.total_steps();
  // max(1, .): with time.steps 0 the loop never runs, but no interval may be 0.
  const long frame_every = output.frame_every > 0 ? output.frame_every : std::max(1L, total);
  long series_every = output.series_every > 0 ? output.series_every : frame_every;
  if (output.series_every == 0 && output.frame_every == 0) series_every = std::max(1L, total / 200);
  series_ = std::make_unique<SeriesOutput<D>>(sim_, (fs::path(out_) / "series.csv").string());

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
    frames_.write();
    series_->add_row(residual_);
    while (sim_.step_index() < total) {
      sim_.step();
      const long step = sim_.step_index();
      if (step % series_every == 0 || step == total) series_->add_row(residual_);
      if (step % frame_every == 0 || step == total) {
        frames_.write();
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

}  // namespace

int run_command(const RunOptions& options) {
  return with_error_handling(options, [&](const CaseSpec& spec) {
    return spec.dimension == 2 ? run_dimension<2>(spec, options) : run_dimension<3>(spec, options);
  });
}

}  // namespace perifrac
