// summary.json of a run (run_summary.hpp).
#include "perifrac/app/run_summary.hpp"

#include <omp.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "perifrac/app/fracture_report.hpp"
#include "perifrac/app/state_hash.hpp"
#include "perifrac/comm/communicator.hpp"
#include "perifrac/io/atomic_file.hpp"

namespace fs = std::filesystem;

namespace perifrac {

template <int D>
void write_run_summary(const Simulation<D>& sim, const std::string& dir, const RunSummaryState& state) {
  nlohmann::json summary;
  summary["status"] = state.status;
  if (!state.message.empty()) summary["message"] = state.message;
  summary["dimension"] = D;
  const Communicator& comm = Communicator::world();
  summary["points"] = sim.total_points();
  summary["mirror_points"] = sim.distributed() ? 0 : sim.points().size() - sim.real_points();
  summary["ranks"] = comm.size();
  if (sim.distributed())  // the halo: ghost points sent per exchange, over all ranks
    summary["halo_points_per_exchange"] = comm.sum(static_cast<long>(sim.halo_points_sent()));
  summary["bonds"] = sim.bond_pairs();
  summary["steps"] = sim.step_index();
  summary["dt"] = sim.dt();
  summary["stable_dt"] = sim.stable_dt();
  summary["time"] = sim.time();
  summary["state_hash"] = state_hash(sim);
  summary["horizon"] = sim.spec().horizon();
  summary["wall_seconds"] = state.wall_seconds;
  summary["threads"] = omp_get_max_threads();
  summary["point_steps_per_second"] =
      state.wall_seconds > 0
          ? static_cast<double>(sim.total_points()) * static_cast<double>(sim.step_index()) / state.wall_seconds
          : 0.0;
  summary["memory_bytes"] = comm.sum(static_cast<long>(sim.memory_bytes()));  // every rank's
  summary["fluid_points"] = sim.fluid() ? sim.fluid()->points().size() : 0;
  if (const auto* fluid = sim.fluid()) summary["fluid_dt"] = fluid->time_step();
  if (const auto* crack = sim.crack_flow()) {  // the fluid carried in the cracks
    summary["crack_cells"] = crack->cells().cells.size();
    summary["crack_stored_volume"] = crack->stored_volume();
  }
  summary["solver"] = sim.is_static() ? "static" : "dynamic";
  if (sim.is_static()) {
    summary["iterations"] = sim.step_index();
    summary["residual"] = state.residual;
    summary["tolerance"] = sim.spec().time.tolerance;
    summary["converged"] = state.converged;
  }
  summary["materials"] = fracture_json(sim.laws());
  if (sim.spec().in_situ.enabled()) summary["in_situ"] = in_situ_json(sim.spec().in_situ, sim.dt(), sim.spec().damping);
  summary["max_damage"] = sim.max_damage();
  summary["broken_bonds"] = sim.broken_bond_halves() / 2;
  if (const auto* contact = sim.contact())
    summary["contact"] = {{"rebuilds", contact->rebuilds()},
                          {"candidate_pairs", contact->list().pairs()},
                          {"max_pairs", contact->max_pairs_seen()},
                          {"min_distance", contact->min_distance_seen()},
                          {"distance", contact->parameters().distance},
                          {"skin", contact->parameters().skin}};
  summary["frames"] = state.frames;
  if (state.checkpoints.written > 0)
    summary["checkpoints"] = {{"written", state.checkpoints.written},
                              {"seconds", state.checkpoints.seconds},
                              {"bytes", state.checkpoints.bytes},
                              {"last_step", state.checkpoints.last_step}};
  if (state.restarted_from_step >= 0) summary["restarted_from_step"] = state.restarted_from_step;
  nlohmann::json bodies = nlohmann::json::array();
  for (const auto& body : sim.body_summaries())
    bodies.push_back({{"name", body.name}, {"points", body.points}, {"bonds", body.bonds}});
  summary["bodies"] = bodies;
  if (comm.root()) write_file_atomically((fs::path(dir) / "summary.json").string(), summary.dump(2) + "\n");
}

template void write_run_summary<2>(const Simulation<2>&, const std::string&, const RunSummaryState&);
template void write_run_summary<3>(const Simulation<3>&, const std::string&, const RunSummaryState&);

}  // namespace perifrac
