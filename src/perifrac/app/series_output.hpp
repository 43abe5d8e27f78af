#pragma once
// The time series of a run (series.csv, docs/output.md): step, time, energies, damage,
// the reactions of constrained boundaries, the fluid's and the contact's columns, the
// probes' columns and, for the static solver, the residual. The columns follow from the
// case; add_row writes one row of the simulation's current state. Each group of columns is
// declared once, its names beside the code that computes its values, so the two cannot
// drift apart (add_row checks that every group wrote as many values as it has names).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "perifrac/app/simulation.hpp"
#include "perifrac/comm/communicator.hpp"
#include "perifrac/io/series_writer.hpp"

namespace perifrac {

template <int D>
class SeriesOutput {
 public:
  // The columns of the case (and the probes' points), then the writer for `path`.
  SeriesOutput(const Simulation<D>& sim, const std::string& path);

  // One row; `residual` is the static solver's relative residual (unused when dynamic).
  void add_row(double residual);
  // The file on rank 0 (every rank computes the rows: their totals are collective).
  void flush() {
    if (Communicator::world().root()) writer_->flush();
  }
  SeriesWriter& writer() { return *writer_; }
  const SeriesWriter& writer() const { return *writer_; }

 private:
  struct ProbeColumns {
    std::string field;
    Index point = 0;
    Vec<D> at = Vec<D>::Zero();  // pressure probes: the probe's point
    int axis = 0;                // fluid_front
    long min_neighbours = 3;     // fluid_front
    bool reversed = false;       // fluid_front along -axis
    Vec<D> direction = Vec<D>::Zero();  // damage_front
    double threshold = 0;               // damage_front (ProbeSpec's, always set)
  };
  // What a row's groups share, computed once a row.
  struct RowState {
    EnergyReport energy;
    double residual = 0;
  };
  struct ColumnGroup {
    std::vector<std::string> names;
    std::function<void(const RowState&, std::vector<double>&)> append;  // names.size() values
  };

  void add_group(std::vector<std::string> names,
                 std::function<void(const RowState&, std::vector<double>&)> append) {
    groups_.push_back({std::move(names), std::move(append)});
  }
  void declare_columns();
  void declare_probe(const ProbeSpec& probe);

  const Simulation<D>& sim_;
  std::vector<ColumnGroup> groups_;
  std::unique_ptr<SeriesWriter> writer_;
};

}  // namespace perifrac
