#include "perifrac/coupling/held_fluid.hpp"

#include "perifrac/neighbors/cell_grid.hpp"

namespace perifrac {

template <int D>
HeldFluidFollower<D>::HeldFluidFollower(const FluidSystem<D>& fluid) {
  for (const std::uint8_t flags : fluid.points().flags)
    if (flags & kFluidHeld) has_held_ = true;
}

template <int D>
void HeldFluidFollower<D>::follow(FluidSystem<D>& fluid, const PointStore<D>& solid) {
  FluidPoints<D>& points = fluid.points();
  const std::vector<Vec<D>>& initial = fluid.initial_positions();
  const long n = static_cast<long>(points.size());
  if (!built_) {
    built_ = true;
    const double radius = 2.0 * fluid.influence().horizon;
    CellGrid<D> grid(solid.reference, radius);
    offset_.assign(points.size() + 1, 0);
    for (long i = 0; i < n; ++i) {
      if (points.flags[i] & kFluidHeld)
        grid.for_each_within(initial[i], radius, [&](Index j) {
          if (static_cast<std::size_t>(j) >= solid.owned) return;
          partner_.push_back(j);
          const double r2 = (solid.reference[j] - initial[i]).squaredNorm();
          weight_.push_back(fluid.influence().from_r2(0.25 * r2));
        });
      offset_[i + 1] = static_cast<std::int64_t>(partner_.size());
    }
  }
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (static_cast<std::size_t>(i + 1) >= offset_.size()) continue;  // appended by an inflow
    if (!(points.flags[i] & kFluidHeld) || offset_[i + 1] == offset_[i]) continue;
    Vec<D> u = Vec<D>::Zero();
    double sum = 0;
    for (std::int64_t k = offset_[i]; k < offset_[i + 1]; ++k) {
      const Index j = partner_[k];
      u += weight_[k] * (solid.position[j] - solid.reference[j]);
      sum += weight_[k];
    }
    points.position[i] = initial[i] + u / sum;
  }
}

template class HeldFluidFollower<2>;
template class HeldFluidFollower<3>;

}  // namespace perifrac
