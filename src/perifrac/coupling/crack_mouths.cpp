#include "perifrac/coupling/crack_mouths.hpp"

#include <algorithm>

#include "perifrac/fluid/equation_of_state.hpp"

namespace perifrac {

template <int D>
CrackMouths<D>::CrackMouths(const FluidPoints<D>& points, const FluidMaterial& material, double radius)
    : points_(points), material_(material), radius_(radius), grid_(points.position, radius) {}

template <int D>
template <typename Visit>
void CrackMouths<D>::for_each_feeder(const Vec<D>& at, Visit&& visit) const {
  grid_.for_each_within(at, radius_, [&](Index i) {
    // Held points keep their density and an inflow's buffer takes its downstream slab's each
    // step (fluid_inflow): mass taken from either would come back, so neither feeds.
    if (!(points_.flags[i] & (kFluidHeld | kFluidPrescribed))) visit(i);
  });
}

template <int D>
std::optional<double> CrackMouths<D>::pressure(const Vec<D>& at) const {
  double sum = 0;
  long count = 0;
  for_each_feeder(at, [&](Index i) {
    sum += tait_pressure(material_, points_.density[i]) - material_.p_b;
    ++count;
  });
  if (count == 0) return std::nullopt;
  return std::max(0.0, sum / static_cast<double>(count));
}

template <int D>
void CrackMouths<D>::take(FluidPoints<D>& points, const Vec<D>& at, double mass) const {
  std::vector<Index> feeders;
  for_each_feeder(at, [&](Index i) { feeders.push_back(i); });
  const double share = mass / static_cast<double>(feeders.size());
  for (const Index i : feeders) {
    points.mass[i] -= share;
    points.density[i] = points.mass[i] / points.volume[i];
  }
}

template class CrackMouths<2>;
template class CrackMouths<3>;

}  // namespace perifrac
