#pragma once
// The time series of a run (series.csv, docs/output.md): step, time, energies, damage,
// the reactions of constrained boundaries, the fluid's and the contact's columns, the
// probes' columns and, for the static solver, the residual. The columns follow from the
// case; add_row writes one row of the simulation's current state.
#include <memory>
#include <string>
#include <vector>

#include "perifrac/app/simulation.hpp"
#include "perifrac/io/series_writer.hpp"

namespace perifrac {

template <int D>
class SeriesOutput {
 public:
  // The columns of the case (and the probes' points), then the writer for `path`.
  SeriesOutput(const Simulation<D>& sim, const std::string& path);

  // One row; `residual` is the static solver's relative residual (unused when dynamic).
  void add_row(double residual);
  void flush() { writer_->flush(); }

 private:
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

  std::vector<std::string> columns();

  const Simulation<D>& sim_;
  std::vector<ProbeColumns> probes_;
  std::unique_ptr<SeriesWriter> writer_;
};

}  // namespace perifrac
