#include "perifrac/neighbors/wall_neighbors.hpp"

#include <stdexcept>

#include "perifrac/core/resize_with_slack.hpp"
#include "perifrac/neighbors/candidate_filter.hpp"
#include "perifrac/neighbors/cell_grid.hpp"

namespace perifrac {

template <int D>
WallVerletList<D>::WallVerletList(double horizon, double skin, double inv_width2)
    : horizon_(horizon), skin_(skin), inv_width2_(inv_width2) {
  if (!(horizon > 0) || !(skin > 0))
    throw std::invalid_argument("WallVerletList: horizon and skin must be positive");
}

template <int D>
bool WallVerletList<D>::needs_rebuild(const std::vector<Vec<D>>& fluid,
                                      const std::vector<Vec<D>>& solid,
                                      std::size_t solid_count) const {
  if (!valid_ || solid_count != solid_count_ || fluid.size() != fluid_at_.size() ||
      solid.size() < solid_count || solid.size() - solid_count != image_count_)
    return true;
  const double half = 0.5 * skin_;
  return moved_beyond<D>(fluid.data(), fluid_at_.data(), static_cast<long>(fluid.size()), half) ||
         moved_beyond<D>(solid.data(), solid_at_.data(), static_cast<long>(solid_count), half);
}

template <int D>
void WallVerletList<D>::rebuild(const std::vector<Vec<D>>& fluid, const std::vector<Vec<D>>& solid,
                                std::size_t solid_count,
                                const std::vector<std::uint8_t>* image_walls) {
  const long n = static_cast<long>(fluid.size());
  const double radius = horizon_ + skin_;
  candidates_.offset.assign(static_cast<std::size_t>(n) + 1, 0);
  candidates_.partner.clear();
  if (n > 0 && solid_count > 0) {
    // The searched points: the real ones and the flagged images, in solid index order.
    std::vector<Index> searched;
    for (std::size_t w = 0; w < solid.size(); ++w)
      if (w < solid_count || (image_walls && w - solid_count < image_walls->size() &&
                              (*image_walls)[w - solid_count]))
        searched.push_back(static_cast<Index>(w));
    std::vector<Vec<D>> at(searched.size());
    for (std::size_t s = 0; s < searched.size(); ++s) at[s] = solid[searched[s]];
    const CellGrid<D> grid(at, radius);
    std::int64_t* offset = candidates_.offset.data();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      std::int64_t c = 0;
      grid.for_each_within(fluid[i], radius, [&](Index) { ++c; });
      offset[i + 1] = c;
    }
    for (long i = 0; i < n; ++i) offset[i + 1] += offset[i];
    resize_with_slack(candidates_.partner, static_cast<std::size_t>(offset[n]));
    Index* partner = candidates_.partner.data();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      std::int64_t k = offset[i];
      grid.for_each_within(fluid[i], radius, [&](Index s) { partner[k++] = searched[s]; });
    }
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
                                             std::size_t solid_count,
                                             const std::vector<std::uint8_t>* image_walls) {
  if (needs_rebuild(fluid, solid, solid_count)) rebuild(fluid, solid, solid_count, image_walls);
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
