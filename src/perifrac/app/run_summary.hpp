#pragma once
// summary.json of a run (docs/output.md): status, sizes, time step, timings, memory, the
// fluid and contact figures, the static solver's iterations and residual, the materials'
// fracture parameters, damage and the bodies.
#include <string>

#include "perifrac/app/simulation.hpp"

namespace perifrac {

// Where the run stands when the summary is written.
struct RunSummaryState {
  std::string status;   // completed, not_converged, interrupted, failed (docs/output.md)
  std::string message;  // empty: none
  double wall_seconds = 0;
  long frames = 0;
  double residual = 0;     // static solver: relative residual of the last iterate
  bool converged = false;  // static solver
};

// Writes DIR/summary.json atomically.
template <int D>
void write_run_summary(const Simulation<D>& sim, const std::string& dir, const RunSummaryState& state);

}  // namespace perifrac
