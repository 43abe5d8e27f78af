#pragma once
// Wall families of the fluid: for each fluid point, the solid points within delta of it
// in the current configuration (the solid points act as fictitious fluid points).
//
// A Verlet list like FluidVerletList, but between two point sets that both move: the
// candidates within delta + skin are found with a CellGrid over the solid and kept until
// a fluid point or a solid point has moved more than skin/2 since that build (their
// relative motion is then at most skin, so no partner within delta can be missed).
// Every update() filters the candidates to exactly the solid points w < solid_count
// (and, with image_cover > 0, the mirror images beyond that no fluid point covered at the
// last rebuild: coupling.mirror_walls) with |y_w - y_i|^2 <= delta^2, and their Gaussian
// weights. An image moves as its root does (reflected), so watching the real points'
// motion covers the images. A rigid box is
// searched once; before, the wall search (a grid over every solid point and a query per
// fluid point, every step) was 8 % of a 3D sloshing step.
#include <cstdint>
#include <vector>

#include "perifrac/core/types.hpp"
#include "perifrac/neighbors/fluid_neighbors.hpp"

namespace perifrac {

template <int D>
class WallVerletList {
 public:
  // inv_width2: the weights omega = exp(-|Y|^2 inv_width2), as in FluidVerletList.
  // image_cover > 0: the solid points from solid_count on (mirror images) are partners
  // too, except those with a fluid point within image_cover (judged at each rebuild);
  // 0: they never are.
  WallVerletList(double horizon, double skin, double inv_width2 = 0.0, double image_cover = 0.0);

  // Brings the wall families up to date: solid points [0, solid_count) of `solid` (and
  // the uncovered images, see image_cover) within the horizon of each point of `fluid`,
  // in CSR (partners in a fixed order per build).
  const FluidFamily& update(const std::vector<Vec<D>>& fluid, const std::vector<Vec<D>>& solid,
                            std::size_t solid_count);
  bool needs_rebuild(const std::vector<Vec<D>>& fluid, const std::vector<Vec<D>>& solid,
                     std::size_t solid_count) const;
  void invalidate() { valid_ = false; }
  // Fixed pairs, as FluidVerletList::fix_pairs: after a rebuild and its filter, updates
  // only re-weigh the family at the current positions.
  void fix_pairs() { fixed_pairs_ = true; }

  const FluidFamily& family() const { return family_; }
  // omega(|y_w - y_i|) of each bond of family(), computed by the filter.
  const std::vector<double>& weights() const { return weights_; }
  long builds() const { return builds_; }
  std::size_t bytes() const;

  // Checkpoints: the whole list, f(name, value). Stored rather than rebuilt: which mirror
  // images a rebuild searched depends on the images' positions at that rebuild, which are
  // not kept.
  template <typename F>
  void for_each_state(F&& f) {
    f("valid", valid_);
    f("builds", builds_);
    f("solid_count", solid_count_);
    f("image_count", image_count_);
    f("fluid_at", fluid_at_);
    f("solid_at", solid_at_);
    f("candidates_offset", candidates_.offset);
    f("candidates_partner", candidates_.partner);
    f("family_offset", family_.offset);
    f("family_partner", family_.partner);
    f("weights", weights_);
  }

 private:
  // Never built, invalidated, or the point sets changed in size: a rebuild even with
  // fixed pairs.
  bool stale(const std::vector<Vec<D>>& fluid, const std::vector<Vec<D>>& solid,
             std::size_t solid_count) const;
  void rebuild(const std::vector<Vec<D>>& fluid, const std::vector<Vec<D>>& solid,
               std::size_t solid_count);

  double horizon_;
  double skin_;
  double inv_width2_;
  double image_cover_;
  bool valid_ = false;
  bool fixed_pairs_ = false;
  long builds_ = 0;
  std::size_t solid_count_ = 0;
  std::size_t image_count_ = 0;
  std::vector<Vec<D>> fluid_at_, solid_at_;  // positions at the last rebuild
  FluidFamily candidates_;
  FluidFamily family_;
  std::vector<double> weights_;
  CandidateScratch scratch_;
};

}  // namespace perifrac
