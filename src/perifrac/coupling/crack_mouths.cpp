#include "perifrac/coupling/crack_mouths.hpp"

#include <algorithm>
#include <cstdint>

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
  const double mean = sum / static_cast<double>(count);
  if (!(mean > 0)) return std::nullopt;
  return mean;
}

// Each feeder's offer to each of the mouths it feeds: its mass above rho(p_b) V over the
// number of those mouths (0 for a point that feeds none). Offers not split among mouths let
// a point that feeds five give five times what it held.
template <int D>
std::vector<double> CrackMouths<D>::offers(const std::vector<Vec<D>>& mouths) const {
  const double rho_free = tait_density(material_, material_.p_b);
  std::vector<int> feeds(points_.size(), 0);
  for (const Vec<D>& at : mouths) for_each_feeder(at, [&](Index i) { ++feeds[i]; });
  std::vector<double> offer(points_.size(), 0.0);
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (feeds[i] > 0) offer[i] = std::max(0.0, points_.mass[i] - rho_free * points_.volume[i]) / feeds[i];
  return offer;
}

template <int D>
void CrackMouths<D>::take(FluidPoints<D>& points, const std::vector<std::pair<Vec<D>, double>>& mouths) const {
  // Shares in proportion to the feeders' offers (from the state before any is taken, what
  // available() counts), not equal ones: equal shares drained the one point at a well's
  // bottom below 0.5 rho0 while its neighbours still held pressure.
  std::vector<Vec<D>> at_of;
  for (const auto& mouth : mouths) at_of.push_back(mouth.first);
  const std::vector<double> offer = offers(at_of);
  std::vector<double> taken(points.size(), 0.0);
  std::vector<std::uint8_t> feeds(points.size(), 0);
  for (const auto& [at, mass] : mouths) {
    std::vector<Index> feeders;
    for_each_feeder(at, [&](Index i) { feeders.push_back(i); });
    double total = 0;
    for (Index i : feeders) total += mass > 0 ? offer[i] : points.volume[i];
    for (Index i : feeders) {
      const double weight = mass > 0 ? offer[i] : points.volume[i];
      taken[i] += total > 0 ? mass * weight / total : mass / static_cast<double>(feeders.size());
      feeds[i] = 1;
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i)
    if (feeds[i]) {
      points.mass[i] -= taken[i];
      points.density[i] = points.mass[i] / points.volume[i];
    }
}

template <int D>
std::vector<double> CrackMouths<D>::available(const std::vector<Vec<D>>& mouths) const {
  const std::vector<double> offer = offers(mouths);
  std::vector<double> out(mouths.size(), 0.0);
  for (std::size_t k = 0; k < mouths.size(); ++k) for_each_feeder(mouths[k], [&](Index i) { out[k] += offer[i]; });
  return out;
}

template class CrackMouths<2>;
template class CrackMouths<3>;

}  // namespace perifrac
