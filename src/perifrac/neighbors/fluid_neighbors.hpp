#pragma once
// Families of the semi-Lagrangian fluid in the current configuration.
//
// A Verlet list: candidates within delta + skin are found with CellGrid and kept
// until some point has moved more than skin/2 since that build (then rebuilt).
// Every update() filters the candidates to exactly the points within delta of the
// current positions, so the family is always B_x = {x' : |y' - y| <= delta}, the
// point itself excluded. Both lists are CSR. The filter compares |Y|^2 <= delta^2,
// which is symmetric in i and j bit for bit, so j is in i's family iff i is in j's
// (neighbors/candidate_filter.hpp).
#include <cstdint>
#include <vector>

#include "perifrac/core/types.hpp"
#include "perifrac/comm/row_share.hpp"

namespace perifrac {

struct FluidFamily {
  std::vector<std::int64_t> offset;  // size points + 1
  std::vector<Index> partner;

  std::size_t points() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::size_t bonds() const { return partner.size(); }
  std::size_t bytes() const {
    return offset.capacity() * sizeof(std::int64_t) + partner.capacity() * sizeof(Index);
  }
};

// Scratch of a Verlet filter (neighbors/candidate_filter.hpp): a row buffer per thread.
struct CandidateScratch {
  std::vector<double> row;
  std::size_t bytes() const { return row.capacity() * sizeof(double); }
};

template <int D>
class FluidVerletList {
 public:
  // horizon: the family radius delta; skin > 0: the extra search distance;
  // inv_width2: the weights are omega = exp(-|Y|^2 inv_width2) (the fluid's Gaussian,
  // fluid/fluid_influence.hpp; 0 gives omega = 1).
  FluidVerletList(double horizon, double skin, double inv_width2 = 0.0);

  // Brings the family up to date with `positions`: rebuilds the candidates when
  // needs_rebuild(), then filters them. Returns the family (valid until the next call).
  const FluidFamily& update(const std::vector<Vec<D>>& positions);

  // True if never built, invalidated, the point count changed, or a point moved
  // more than skin/2 since the last build.
  bool needs_rebuild(const std::vector<Vec<D>>& positions) const;
  // Finds the candidates within horizon + skin with a CellGrid (no filtering).
  void rebuild(const std::vector<Vec<D>>& positions);
  // Forces a rebuild at the next update() (after points were reordered, added or removed).
  void invalidate() { valid_ = false; }
  // Fixed pairs (for points that follow a solid, coupling/held_fluid.hpp): the family is
  // the filter at the positions of the last rebuild, and later updates only re-weigh it
  // at the current positions (no Verlet rebuild unless invalidated or the count changes).
  // Why: pairs of a lattice lie exactly on the horizon, and a list filtered anew drops and
  // takes them back as the points move by round-off-sized amounts, a force that jumps.
  void fix_pairs() { fixed_pairs_ = true; }
  // A distributed run: the filter keeps only this rank's rows (comm/row_share.hpp).
  void share_rows(const RowShare& share) { share_ = share; }
  // The blocks of the last rebuild (the sweeps' gathers use them).
  const RowShare& share() const { return share_; }

  const FluidFamily& family() const { return family_; }
  const FluidFamily& candidates() const { return candidates_; }
  // omega of each bond of family(), computed by the filter (symmetric bit for bit).
  const std::vector<double>& weights() const { return weights_; }
  double horizon() const { return horizon_; }
  double skin() const { return skin_; }
  long builds() const { return builds_; }  // number of rebuilds so far
  std::size_t bytes() const;

  // Checkpoints: what rebuilds the list identically, f(name, value). The candidates are
  // not stored: restored() finds them again from the positions of the last build.
  template <typename F>
  void for_each_state(F&& f) {
    f("built_at", built_at_);
    f("builds", builds_);
    f("valid", valid_);
  }
  // After for_each_state restored the state: the candidates of the last build (in the
  // same order), filtered at `positions` (those of the last update()).
  void restored(const std::vector<Vec<D>>& positions);

 private:
  // Never built, invalidated, or the point count changed: a rebuild even with fixed pairs.
  bool stale(const std::vector<Vec<D>>& positions) const;
  void filter(const std::vector<Vec<D>>& positions);

  double horizon_;
  double skin_;
  double inv_width2_;
  bool valid_ = false;
  bool fixed_pairs_ = false;
  long builds_ = 0;
  std::vector<Vec<D>> built_at_;  // positions at the last rebuild
  FluidFamily candidates_;
  FluidFamily family_;
  std::vector<double> weights_;
  CandidateScratch scratch_;
  RowShare share_;
};

}  // namespace perifrac
