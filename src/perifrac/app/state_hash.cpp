// state_hash of summary.json (state_hash.hpp).
#include "perifrac/app/state_hash.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <numeric>
#include <cstring>
#include <vector>

#include "perifrac/comm/communicator.hpp"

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

// The solid's part as 64-bit words, one record per owned point: id, position, velocity,
// the count of intact partners and their ids, ascending (the CSR order follows the memory
// order). A distributed run gathers every rank's records to rank 0.
template <int D>
std::vector<std::uint64_t> solid_records(const Simulation<D>& sim) {
  const PointStore<D>& points = sim.points();
  const BondFamilies& bonds = sim.bonds();
  std::vector<std::uint64_t> words;
  std::vector<std::int64_t> partners;
  for (std::size_t i = 0; i < sim.real_points(); ++i) {
    words.push_back(static_cast<std::uint64_t>(points.global_id[i]));
    for (int d = 0; d < D; ++d) words.push_back(std::bit_cast<std::uint64_t>(points.position[i][d]));
    for (int d = 0; d < D; ++d) words.push_back(std::bit_cast<std::uint64_t>(points.velocity[i][d]));
    partners.clear();
    for (std::int64_t b = bonds.offset[i]; b < bonds.offset[i + 1]; ++b)
      if (bonds.intact[b]) partners.push_back(points.global_id[bonds.partner[b]]);
    std::sort(partners.begin(), partners.end());
    words.push_back(partners.size());  // where one family ends
    for (const std::int64_t id : partners) words.push_back(static_cast<std::uint64_t>(id));
  }
  return words;
}

// Every rank's records (rank 0; the others get nothing), as one list of words.
std::vector<std::uint64_t> gathered(const std::vector<std::uint64_t>& mine) {
  const Communicator& comm = Communicator::world();
  if (!comm.distributed()) return mine;
  std::vector<char> bytes(mine.size() * sizeof(std::uint64_t));
  std::memcpy(bytes.data(), mine.data(), bytes.size());
  std::vector<std::uint64_t> all;
  for (const std::vector<char>& part : comm.gather(bytes)) {
    const std::size_t start = all.size();
    all.resize(start + part.size() / sizeof(std::uint64_t));
    std::memcpy(all.data() + start, part.data(), part.size());
  }
  return all;
}

}  // namespace

template <int D>
std::string state_hash(const Simulation<D>& sim) {
  Fnv1a64 hash;
  const std::vector<std::uint64_t> words = gathered(solid_records(sim));
  std::vector<std::pair<std::int64_t, std::size_t>> starts;  // (id, first word) of each record
  for (std::size_t k = 0; k < words.size(); k += 1 + 2 * D + 1 + words[k + 2 * D + 1])
    starts.emplace_back(static_cast<std::int64_t>(words[k]), k);
  std::sort(starts.begin(), starts.end());
  for (const auto& [id, k] : starts) {
    const std::size_t length = 1 + 2 * D + 1 + words[k + 2 * D + 1];
    for (std::size_t w = k; w < k + length; ++w) hash.add(words[w]);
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
  // Rank 0 hashed every rank's records; the others learn its value.
  return Communicator::world().broadcast(fmt::format("{:016x}", hash.value()), 0);
}

template std::string state_hash<2>(const Simulation<2>&);
template std::string state_hash<3>(const Simulation<3>&);

}  // namespace perifrac
