// state_hash of summary.json (state_hash.hpp).
#include "perifrac/app/state_hash.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <numeric>
#include <vector>

namespace perifrac {

void Fnv1a64::add(double value) { add(std::bit_cast<std::uint64_t>(value)); }

namespace {

// Indices [0, count) ordered by their global id: the order in memory (the cell sort, and
// later the rank's share) must not change the hash.
std::vector<std::size_t> by_global_id(const std::vector<std::int64_t>& ids, std::size_t count) {
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&ids](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
  return order;
}

template <int D>
void add_vector(Fnv1a64& hash, const Vec<D>& v) {
  for (int d = 0; d < D; ++d) hash.add(v[d]);
}

}  // namespace

template <int D>
std::string state_hash(const Simulation<D>& sim) {
  Fnv1a64 hash;
  const PointStore<D>& points = sim.points();
  const BondFamilies& bonds = sim.bonds();
  std::vector<std::int64_t> partners;
  for (const std::size_t i : by_global_id(points.global_id, sim.real_points())) {
    hash.add(points.global_id[i]);
    add_vector<D>(hash, points.position[i]);
    add_vector<D>(hash, points.velocity[i]);
    partners.clear();  // by global id too: the CSR order follows the memory order
    for (std::int64_t b = bonds.offset[i]; b < bonds.offset[i + 1]; ++b)
      if (bonds.intact[b]) partners.push_back(points.global_id[bonds.partner[b]]);
    std::sort(partners.begin(), partners.end());
    hash.add(static_cast<std::uint64_t>(partners.size()));  // where one family ends
    for (const std::int64_t id : partners) hash.add(id);
  }
  if (const auto* fluid = sim.fluid()) {
    const FluidPoints<D>& fp = fluid->points();
    for (const std::size_t i : by_global_id(fp.global_id, fp.size())) {
      hash.add(fp.global_id[i]);
      add_vector<D>(hash, fp.position[i]);
      add_vector<D>(hash, fp.velocity[i]);
      hash.add(fp.density[i]);
    }
  }
  return fmt::format("{:016x}", hash.value());
}

template std::string state_hash<2>(const Simulation<2>&);
template std::string state_hash<3>(const Simulation<3>&);

}  // namespace perifrac
