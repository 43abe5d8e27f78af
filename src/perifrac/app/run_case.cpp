// `perifrac run`: drives a Simulation through its steps (dynamic) or iterations (static)
// and writes the output folder: the resolved case, frames (frame_output.hpp), the time
// series (series_output.hpp), checkpoints (checkpoint.hpp) and summary.json
// (run_summary.hpp), the last on every ending (completed, not_converged, interrupted,
// failed). `run --restart DIR` continues from DIR/checkpoint.h5 (restart.cpp builds the
// Simulation). Exit codes: exit_codes.hpp.
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <csignal>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <utility>

#include "perifrac/app/checkpoint.hpp"
#include "perifrac/app/commands.hpp"
#include "perifrac/app/exit_codes.hpp"
#include "perifrac/app/fracture_report.hpp"
#include "perifrac/app/frame_output.hpp"
#include "perifrac/app/output_folder.hpp"
#include "perifrac/app/progress.hpp"
#include "perifrac/app/restart.hpp"
#include "perifrac/app/run_status.hpp"
#include "perifrac/app/run_summary.hpp"
#include "perifrac/app/series_output.hpp"
#include "perifrac/app/simulation.hpp"
#include "perifrac/app/stop_signal.hpp"
#include "perifrac/comm/communicator.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/atomic_file.hpp"
#include "perifrac/io/case_reader.hpp"

namespace fs = std::filesystem;

namespace perifrac {

namespace {

// How the steps (or iterations) ended, when no exception ended them.
enum class Ending { completed, not_converged, interrupted };

// A stop signal reaches each rank at its own moment: the ranks stop together, at the
// first step where any of them has seen it.
bool stop_agreed() { return Communicator::world().any(stop_requested()); }

template <int D>
class CaseRunner {
 public:
  CaseRunner(Simulation<D>& sim, std::string out_dir, std::string stem, bool overwrite)
      : sim_(sim), out_(std::move(out_dir)), stem_(std::move(stem)), overwrite_(overwrite),
        frames_(sim, out_, stem_) {}

  // A restart: `sim` holds the checkpoint's state; the output continues from `output`.
  void restart_from(OutputState output) { restart_ = std::move(output); }
  int run(const std::string& resolved_yaml);

 private:
  void write_summary(const std::string& status, const std::string& message, double wall) {
    RunSummaryState state;
    state.status = status;
    state.message = message;
    state.wall_seconds = wall;
    state.frames = frames_.frames();
    state.residual = residual_;
    state.converged = converged_;
    state.checkpoints = checkpoints_;
    state.restarted_from_step = restart_ ? restart_step_ : -1;
    write_run_summary(sim_, out_, state);
  }
  // The output's bookkeeping: what a restart continues from.
  OutputState output_state() const;
  void restore_output();
  // DIR/checkpoint.h5 of the current step (once per step), and the log line.
  void checkpoint(const Progress& progress);
  // After a step: a checkpoint if checkpoint_every steps or checkpoint_wall_seconds passed.
  void checkpoint_if_due(const Progress& progress);
  bool checkpoints_enabled() const {
    return sim_.spec().output.checkpoint_every > 0 || sim_.spec().output.checkpoint_wall_seconds > 0;
  }
  void print_setup() const;
  // The steps, until the end or a stop signal (stop_signal.hpp).
  Ending advance(Progress& progress);
  // time.solver static: relax until the residual is below the tolerance, max_iterations or
  // a stop signal.
  Ending relax(Progress& progress);
  double relative_residual();
  // The series row and the frame of the current step, each if due (or `last`), so that the
  // output of the last step taken is always on disk.
  void record(bool last);
  // Interrupted: the current step's row and frame as at a last step, and the log line.
  void record_interruption(Progress& progress);

  Simulation<D>& sim_;
  std::string out_;
  std::string stem_;
  bool overwrite_;
  FrameOutput<D> frames_;
  std::unique_ptr<SeriesOutput<D>> series_;
  long frame_every_ = 1, series_every_ = 1;
  long last_row_ = -1, last_frame_ = -1;  // the steps of the latest row and frame written
  double residual_ = 0;           // static: relative residual of the current iterate
  double initial_force_norm_ = 0; // static: ||F|| at iteration 0 (fallback reference)
  bool converged_ = false;
  std::string case_text_;          // the resolved case, stored in each checkpoint
  std::optional<OutputState> restart_;
  long restart_step_ = -1;
  CheckpointSummary checkpoints_;
  double last_checkpoint_wall_ = 0;  // elapsed seconds at the latest checkpoint
};

template <int D>
OutputState CaseRunner<D>::output_state() const {
  OutputState output;
  output.stem = stem_;
  output.series_columns = series_->writer().columns();
  output.series_rows = series_->writer().row_values();
  output.frames = frames_.frames();
  output.pvd = frames_.pvd().frames();
  output.last_row = last_row_;
  output.last_frame = last_frame_;
  output.initial_force_norm = initial_force_norm_;
  return output;
}

template <int D>
void CaseRunner<D>::restore_output() {
  const OutputState& output = *restart_;
  if (output.series_columns != series_->writer().columns())
    throw InputError(checkpoint_path(out_), 0, 0, "",
                     "the checkpoint's series.csv has other columns than this case writes");
  series_->writer().restore_rows(output.series_rows);  // written by run(), where a failure is reported
  frames_.restore(output.frames, output.pvd);
  last_row_ = output.last_row;
  last_frame_ = output.last_frame;
  initial_force_norm_ = output.initial_force_norm;
  restart_step_ = sim_.step_index();
  fmt::print(stderr, "perifrac: restarting from {} {} (t = {:.6g} s) of {}\n",
             sim_.is_static() ? "iteration" : "step", sim_.step_index(), sim_.time(),
             checkpoint_path(out_));
}

template <int D>
void CaseRunner<D>::checkpoint(const Progress& progress) {
  if (checkpoints_.last_step == sim_.step_index()) return;
  const double start = progress.elapsed_seconds();
  checkpoints_.bytes = write_checkpoint(sim_, case_text_, output_state(), checkpoint_path(out_));
  const double seconds = progress.elapsed_seconds() - start;
  ++checkpoints_.written;
  checkpoints_.seconds += seconds;
  checkpoints_.last_step = sim_.step_index();
  last_checkpoint_wall_ = progress.elapsed_seconds();
  progress.clear_line();
  fmt::print(stderr, "perifrac: checkpoint at {} {}: {} ({:.3g} MB, {:.3g} s)\n",
             sim_.is_static() ? "iteration" : "step", sim_.step_index(), checkpoint_path(out_),
             static_cast<double>(checkpoints_.bytes) / 1e6, seconds);
}

template <int D>
void CaseRunner<D>::checkpoint_if_due(const Progress& progress) {
  const OutputSpec& output = sim_.spec().output;
  const bool by_steps = output.checkpoint_every > 0 && sim_.step_index() % output.checkpoint_every == 0;
  // Each rank has its own clock: the ranks write together when any of them finds it due.
  const bool by_clock = output.checkpoint_wall_seconds > 0 &&
                        Communicator::world().any(progress.elapsed_seconds() - last_checkpoint_wall_ >=
                                                  output.checkpoint_wall_seconds);
  if (by_steps || by_clock) checkpoint(progress);
}

template <int D>
double CaseRunner<D>::relative_residual() {
  const Residual r = sim_.residual();
  if (sim_.step_index() == 0) initial_force_norm_ = r.force_norm;
  return perifrac::relative_residual(r, initial_force_norm_);
}

template <int D>
void CaseRunner<D>::record(bool last) {
  const long step = sim_.step_index();
  if ((step % series_every_ == 0 || last) && last_row_ != step) {
    series_->add_row(residual_);
    last_row_ = step;
  }
  if ((step % frame_every_ == 0 || last) && last_frame_ != step) {
    frames_.write();
    series_->flush();
    last_frame_ = step;
  }
}

template <int D>
void CaseRunner<D>::record_interruption(Progress& progress) {
  record(true);
  series_->flush();
  checkpoint(progress);  // whatever output.checkpoint_every: the run is to be continued
  const int signal = stop_signal();
  fmt::print(stderr, "\nperifrac: interrupted by {} at {} {} (t = {:.6g} s), wall {:.1f} s; output "
             "written up to it\n", signal == SIGINT ? "SIGINT" : "SIGTERM",
             sim_.is_static() ? "iteration" : "step", sim_.step_index(), sim_.time(),
             progress.elapsed_seconds());
}

template <int D>
Ending CaseRunner<D>::relax(Progress& progress) {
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
  if (!restart_) record(true);
  while (!converged_ && sim_.step_index() < limit && !stop_agreed()) {
    sim_.relax_step();
    residual_ = relative_residual();
    converged_ = residual_ <= tolerance;
    const long it = sim_.step_index();
    const bool last = converged_ || it == limit;
    record(last);
    if (it % log_every == 0 && !last) log("iteration");
    checkpoint_if_due(progress);
  }
  if (!converged_ && sim_.step_index() < limit) {
    record_interruption(progress);
    return Ending::interrupted;
  }
  log(converged_ ? "converged at iteration" : "NOT converged after iteration");
  if (checkpoints_enabled()) checkpoint(progress);  // more iterations may continue from it
  return converged_ ? Ending::completed : Ending::not_converged;
}

template <int D>
Ending CaseRunner<D>::advance(Progress& progress) {
  const long total = sim_.total_steps();
  if (!restart_) record(true);
  while (sim_.step_index() < total && !stop_agreed()) {
    sim_.step();
    record(sim_.step_index() == total);
    progress.update(sim_.step_index(), sim_.time());
    checkpoint_if_due(progress);
  }
  if (sim_.step_index() < total) {
    record_interruption(progress);
    return Ending::interrupted;
  }
  progress.finish(sim_.step_index(), sim_.time());
  if (checkpoints_enabled()) checkpoint(progress);  // a later end_time may continue from it
  if (const auto* contact = sim_.contact())
    fmt::print(stderr, "perifrac: contact: {} list rebuilds, at most {} pairs in contact, min distance "
               "{:.4g} dx (contact distance {:.4g} dx; dx the finest body spacing)\n",
               contact->rebuilds(), contact->max_pairs_seen(),
               contact->min_distance_seen() / sim_.spec().min_body_spacing(),
               contact->parameters().distance / sim_.spec().min_body_spacing());
  return Ending::completed;
}

template <int D>
void CaseRunner<D>::print_setup() const {
  const long total = sim_.total_steps();
  for (const std::string& warning : sim_.setup_warnings())
    fmt::print(stderr, "perifrac: warning: {}\n", warning);
  if (!sim_.is_static() && sim_.dt() > sim_.stable_dt())
    fmt::print(stderr, "perifrac: warning: dt = {:.4g} s exceeds the estimated stable step {:.4g} s\n",
               sim_.dt(), sim_.stable_dt());
  if (sim_.is_static())
    fmt::print(stderr, "perifrac: {} points, {} bonds, static (adaptive dynamic relaxation, tolerance "
               "{:.1e}, at most {} iterations), {} threads -> {}\n",
               sim_.total_points(), sim_.bond_pairs(), sim_.spec().time.tolerance, total,
               omp_get_max_threads(), out_);
  else
    fmt::print(stderr, "perifrac: {} points, {} bonds, dt = {:.4g} s, {} steps, {} threads -> {}\n",
               sim_.total_points(), sim_.bond_pairs(), sim_.dt(), total, omp_get_max_threads(), out_);
  if (sim_.distributed()) {
    const Communicator& comm = Communicator::world();
    fmt::print(stderr, "perifrac: {} ranks (Zoltan RCB), rank 0 holds {} points and {} ghosts; {} ghost "
               "points sent per exchange over all ranks\n",
               comm.size(), sim_.real_points(), sim_.points().ghosts(),
               comm.sum(static_cast<long>(sim_.halo_points_sent())));
  }
  if (const auto* fluid = sim_.fluid())
    fmt::print(stderr, "perifrac: {} fluid points, fluid dt {:.4g} s\n", fluid->points().size(),
               fluid->time_step());
  for (const std::string& line : fracture_setup_lines(sim_.laws(), sim_.spec().in_situ, sim_.dt(), sim_.spec().damping))
    fmt::print(stderr, "perifrac: {}\n", line);
}

template <int D>
int CaseRunner<D>::run(const std::string& resolved_yaml) {
  frames_.prepare();  // bad input (output.fields, apertures): fails before writing anything
  const Communicator& comm = Communicator::world();
  if (comm.root()) {  // the folder is rank 0's; the other ranks write only their frame pieces
    if (overwrite_) remove_run_files(out_, stem_);  // refuse_other_run has let it through
    fs::create_directories(fs::path(out_) / "frames");
    write_file_atomically((fs::path(out_) / "case.resolved.yaml").string(), resolved_yaml);
  }
  comm.barrier();
  case_text_ = resolved_yaml;
  const OutputSpec& output = sim_.spec().output;
  const long total = sim_.total_steps();
  // max(1, .): with time.steps 0 the loop never runs, but no interval may be 0.
  frame_every_ = output.frame_every > 0 ? output.frame_every : std::max(1L, total);
  series_every_ = output.series_every > 0 ? output.series_every : frame_every_;
  if (output.series_every == 0 && output.frame_every == 0) series_every_ = std::max(1L, total / 200);
  series_ = std::make_unique<SeriesOutput<D>>(sim_, (fs::path(out_) / "series.csv").string());
  if (restart_) restore_output();
  print_setup();
  Progress progress(total, stderr, [this] { return run_status(sim_); });
  if (restart_) progress.resume_from(sim_.step_index());
  Ending ending = Ending::completed;
  try {
    if (restart_)
      series_->flush();  // drops the rows a killed run wrote after its checkpoint
    else
      sim_.initialise();  // a restart's forces are the checkpoint's
    ending = sim_.is_static() ? relax(progress) : advance(progress);
  } catch (const NumericalError& error) {
    fmt::print(stderr, "\nperifrac: error: {}\n", error.what());
    series_->flush();
    write_summary("failed", error.what(), progress.elapsed_seconds());
    return kExitNumerical;
  } catch (const std::exception& error) {
    // Any other failure (a frame, series or checkpoint write, memory) still leaves a summary
    // saying so, if it can be written; the exit code stays that of the error (exit_codes.hpp:
    // 1 for a write).
    try {
      write_summary("failed", error.what(), progress.elapsed_seconds());
    } catch (const std::exception&) {
    }
    throw;
  }
  series_->flush();
  switch (ending) {
    case Ending::completed:
      write_summary("completed", "", progress.elapsed_seconds());
      return kExitOk;
    case Ending::not_converged:
      write_summary("not_converged", "residual above the tolerance at max_iterations",
                    progress.elapsed_seconds());
      return kExitNotConverged;
    case Ending::interrupted:
      break;
  }
  write_summary("interrupted", stop_signal() == SIGINT ? "SIGINT" : "SIGTERM", progress.elapsed_seconds());
  return kExitInterrupted;
}

std::string default_output_dir(const std::string& case_path) {
  const fs::path path(case_path);
  return (path.parent_path() / path.stem()).string();
}

template <int D>
int run_dimension(const CaseSpec& spec, const RunOptions& options) {
  const std::string out = options.output_dir.empty() ? default_output_dir(options.case_path)
                                                     : options.output_dir;
  refuse_other_run(out, options.overwrite);  // before the set-up, which may take minutes
  Simulation<D> sim(spec, options.max_memory);
  CaseRunner<D> runner(sim, out, fs::path(options.case_path).stem().string(), options.overwrite);
  return runner.run(resolved_case_yaml(spec));
}

// run --restart DIR: the Simulation of the checkpoint's case (with the --set that may
// change), its state restored, the output continued in DIR.
template <int D>
int restart_dimension(const RestartCase& restart, const RunOptions& options) {
  std::unique_ptr<Simulation<D>> sim;
  OutputState output;
  {
    const CheckpointReader file(restart.checkpoint);
    sim = std::make_unique<Simulation<D>>(restart.spec, options.max_memory);
    restore_checkpoint(*sim, file, output);
  }
  refuse_end_before_checkpoint(restart, sim->step_index(), sim->total_steps());
  CaseRunner<D> runner(*sim, restart.dir, output.stem, false);
  runner.restart_from(std::move(output));
  return runner.run(resolved_case_yaml(restart.spec));
}

}  // namespace

int run_command(const RunOptions& options) {
  install_stop_handlers();
  if (!options.restart_dir.empty())
    return with_exit_codes([&] {
      const RestartCase restart = read_restart_case(options);
      return restart.spec.dimension == 2 ? restart_dimension<2>(restart, options)
                                         : restart_dimension<3>(restart, options);
    });
  return with_error_handling(options, [&](const CaseSpec& spec) {
    return spec.dimension == 2 ? run_dimension<2>(spec, options) : run_dimension<3>(spec, options);
  });
}

}  // namespace perifrac
