#include "perifrac/neighbors/fluid_neighbors.hpp"

#include <algorithm>
#include <stdexcept>

#include "perifrac/neighbors/candidate_filter.hpp"
#include "perifrac/neighbors/cell_grid.hpp"

namespace perifrac {

template <int D>
FluidVerletList<D>::FluidVerletList(double horizon, double skin, double inv_width2)
    : horizon_(horizon), skin_(skin), inv_width2_(inv_width2) {
  if (!(horizon > 0) || !(skin > 0))
    throw std::invalid_argument("FluidVerletList: horizon and skin must be positive");
}

template <int D>
bool FluidVerletList<D>::stale(const std::vector<Vec<D>>& positions) const {
  return !valid_ || positions.size() != built_at_.size();
}

template <int D>
bool FluidVerletList<D>::needs_rebuild(const std::vector<Vec<D>>& positions) const {
  if (stale(positions)) return true;
  return moved_beyond<D>(positions.data(), built_at_.data(), static_cast<long>(positions.size()),
                         0.5 * skin_);
}

template <int D>
void FluidVerletList<D>::rebuild(const std::vector<Vec<D>>& positions) {
  const double radius = horizon_ + skin_;
  if (!positions.empty()) {
    const CellGrid<D> grid(positions, radius);
    find_candidates<D>(grid, positions, radius,
                       [](long i, Index j) { return j != i ? j : Index{-1}; }, candidates_);
  } else {
    candidates_.offset.assign(1, 0);
    candidates_.partner.clear();
  }
  share_.balance(candidates_.offset);  // a distributed run: each rank's block of rows
  built_at_ = positions;
  valid_ = true;
  ++builds_;
}

template <int D>
void FluidVerletList<D>::filter(const std::vector<Vec<D>>& positions) {
  filter_candidates<D>(positions, positions, candidates_, horizon_, inv_width2_, family_, weights_,
                       scratch_, share_.rows(static_cast<long>(positions.size())));
}

template <int D>
const FluidFamily& FluidVerletList<D>::update(const std::vector<Vec<D>>& positions) {
  if (fixed_pairs_ && !stale(positions)) {
    reweigh_family<D>(positions, positions, family_, inv_width2_, weights_);
    return family_;
  }
  if (needs_rebuild(positions)) rebuild(positions);
  filter(positions);
  return family_;
}

template <int D>
void FluidVerletList<D>::restored(const std::vector<Vec<D>>& positions) {
  if (!valid_) return;
  const std::vector<Vec<D>> at = built_at_;
  const long builds = builds_;
  rebuild(at);
  builds_ = builds;
  if (fixed_pairs_) {  // the family of the last rebuild, weighed where the points are now
    filter(at);
    reweigh_family<D>(positions, positions, family_, inv_width2_, weights_);
    return;
  }
  filter(positions);
}

template <int D>
std::size_t FluidVerletList<D>::bytes() const {
  return candidates_.bytes() + family_.bytes() + built_at_.capacity() * sizeof(Vec<D>) +
         scratch_.bytes() + weights_.capacity() * sizeof(double);
}

template class FluidVerletList<2>;
template class FluidVerletList<3>;

}  // namespace perifrac
