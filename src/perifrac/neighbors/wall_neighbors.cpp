#include "perifrac/neighbors/wall_neighbors.hpp"

#include <stdexcept>

#include "perifrac/neighbors/candidate_filter.hpp"
#include "perifrac/neighbors/cell_grid.hpp"

namespace perifrac {

template <int D>
WallVerletList<D>::WallVerletList(double horizon, double skin, double inv_width2,
                                  double image_cover)
    : horizon_(horizon), skin_(skin), inv_width2_(inv_width2), image_cover_(image_cover) {
  if (!(horizon > 0) || !(skin > 0))
    throw std::invalid_argument("WallVerletList: horizon and skin must be positive");
}

template <int D>
bool WallVerletList<D>::stale(const std::vector<Vec<D>>& fluid, const std::vector<Vec<D>>& solid,
                              std::size_t solid_count) const {
  return !valid_ || solid_count != solid_count_ || fluid.size() != fluid_at_.size() ||
         solid.size() < solid_count || solid.size() - solid_count != image_count_;
}

template <int D>
bool WallVerletList<D>::needs_rebuild(const std::vector<Vec<D>>& fluid,
                                      const std::vector<Vec<D>>& solid,
                                      std::size_t solid_count) const {
  if (stale(fluid, solid, solid_count)) return true;
  const double half = 0.5 * skin_;
  return moved_beyond<D>(fluid.data(), fluid_at_.data(), static_cast<long>(fluid.size()), half) ||
         moved_beyond<D>(solid.data(), solid_at_.data(), static_cast<long>(solid_count), half);
}

template <int D>
void WallVerletList<D>::rebuild(const std::vector<Vec<D>>& fluid, const std::vector<Vec<D>>& solid,
                                std::size_t solid_count) {
  const double radius = horizon_ + skin_;
  if (!fluid.empty() && solid_count > 0) {
    // The searched points, in solid index order: the real ones, and with image_cover > 0
    // the images no fluid point lies within image_cover of (taken anew at every rebuild:
    // a moving fluid may come to cover an image or leave it).
    std::vector<Index> searched;
    for (std::size_t w = 0; w < solid_count; ++w) searched.push_back(static_cast<Index>(w));
    if (image_cover_ > 0 && solid.size() > solid_count) {
      const CellGrid<D> fluid_grid(fluid, image_cover_);
      for (std::size_t w = solid_count; w < solid.size(); ++w) {
        bool covered = false;
        fluid_grid.for_each_within(solid[w], image_cover_, [&](Index) { covered = true; });
        if (!covered) searched.push_back(static_cast<Index>(w));
      }
    }
    std::vector<Vec<D>> at(searched.size());
    for (std::size_t s = 0; s < searched.size(); ++s) at[s] = solid[searched[s]];
    const CellGrid<D> grid(at, radius);
    find_candidates<D>(grid, fluid, radius, [&](long, Index s) { return searched[s]; }, candidates_);
  } else {
    candidates_.offset.assign(fluid.size() + 1, 0);
    candidates_.partner.clear();
  }
  fluid_at_ = fluid;
  solid_at_.assign(solid.begin(), solid.begin() + static_cast<long>(solid_count));
  image_count_ = solid.size() - solid_count;
  solid_count_ = solid_count;
  valid_ = true;
  ++builds_;
}

template <int D>
const FluidFamily& WallVerletList<D>::update(const std::vector<Vec<D>>& fluid,
                                             const std::vector<Vec<D>>& solid,
                                             std::size_t solid_count) {
  if (fixed_pairs_ && !stale(fluid, solid, solid_count)) {
    reweigh_family<D>(fluid, solid, family_, inv_width2_, weights_);
    return family_;
  }
  if (needs_rebuild(fluid, solid, solid_count)) rebuild(fluid, solid, solid_count);
  filter_candidates<D>(fluid, solid, candidates_, horizon_, inv_width2_, family_, weights_, scratch_);
  return family_;
}

template <int D>
std::size_t WallVerletList<D>::bytes() const {
  return candidates_.bytes() + family_.bytes() +
         (fluid_at_.capacity() + solid_at_.capacity()) * sizeof(Vec<D>) +
         weights_.capacity() * sizeof(double) + scratch_.bytes();
}

template class WallVerletList<2>;
template class WallVerletList<3>;

}  // namespace perifrac
