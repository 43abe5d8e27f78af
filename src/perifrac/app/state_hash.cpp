// state_hash of summary.json (state_hash.hpp).
#include "perifrac/app/state_hash.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <numeric>
#include <limits>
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
// order).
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

// A distributed run's solid records in global-id order, without gathering them: each
// rank cuts its sorted ids into runs of consecutive ids, the runs (a few per row of the
// lattice at a cut) are all-gathered, and the hash is handed from rank to rank in the runs'
// order, each adding its own records of a run (an id no rank holds lies between runs). The
// value is that of the one stream of records taken in id order, as on one rank.
struct IdRun {
  std::int64_t first = 0, last = 0;
  int rank = 0;
};

std::vector<IdRun> id_runs_of_all_ranks(const std::vector<std::int64_t>& sorted_ids) {
  const Communicator& comm = Communicator::world();
  std::vector<std::int64_t> mine;  // (first, last, rank) triples
  for (std::size_t k = 0; k < sorted_ids.size(); ++k) {
    if (k > 0 && sorted_ids[k] == sorted_ids[k - 1] + 1) {
      mine[mine.size() - 2] = sorted_ids[k];
      continue;
    }
    mine.insert(mine.end(), {sorted_ids[k], sorted_ids[k], comm.rank()});
  }
  const std::vector<std::int64_t> all = comm.all_gather(mine);
  std::vector<IdRun> runs;
  for (std::size_t k = 0; k + 2 < all.size(); k += 3) runs.push_back({all[k], all[k + 1], static_cast<int>(all[k + 2])});
  std::sort(runs.begin(), runs.end(), [](const IdRun& a, const IdRun& b) { return a.first < b.first; });
  return runs;
}

}  // namespace

template <int D>
std::string state_hash(const Simulation<D>& sim) {
  const Communicator& comm = Communicator::world();
  Fnv1a64 hash;
  const std::vector<std::uint64_t> words = solid_records(sim);
  std::vector<std::pair<std::int64_t, std::size_t>> starts;  // (id, first word) of each record
  for (std::size_t k = 0; k < words.size(); k += 1 + 2 * D + 1 + words[k + 2 * D + 1])
    starts.emplace_back(static_cast<std::int64_t>(words[k]), k);
  std::sort(starts.begin(), starts.end());
  std::size_t next = 0;  // the next of this rank's records to hash
  const auto add_records_through = [&](std::int64_t last_id) {
    for (; next < starts.size() && starts[next].first <= last_id; ++next) {
      const std::size_t k = starts[next].second;
      const std::size_t length = 1 + 2 * D + 1 + words[k + 2 * D + 1];
      for (std::size_t w = k; w < k + length; ++w) hash.add(words[w]);
    }
  };
  if (!comm.distributed()) {
    add_records_through(std::numeric_limits<std::int64_t>::max());
  } else {
    std::vector<std::int64_t> ids(starts.size());
    for (std::size_t r = 0; r < starts.size(); ++r) ids[r] = starts[r].first;
    const std::vector<IdRun> runs = id_runs_of_all_ranks(ids);
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (runs[r].rank != comm.rank()) continue;
      if (r > 0 && runs[r - 1].rank != comm.rank()) hash.resume(comm.receive_word(runs[r - 1].rank));
      add_records_through(runs[r].last);
      if (r + 1 < runs.size() && runs[r + 1].rank != comm.rank()) comm.send_word(hash.value(), runs[r + 1].rank);
    }
    // Rank 0 goes on with the fluid (the same on every rank).
    const int last = runs.empty() ? 0 : runs.back().rank;
    if (last != 0 && comm.rank() == last) comm.send_word(hash.value(), 0);
    if (last != 0 && comm.root()) hash.resume(comm.receive_word(last));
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
  // Rank 0 holds the whole stream's value; the others learn it.
  return comm.broadcast(fmt::format("{:016x}", hash.value()), 0);
}

template std::string state_hash<2>(const Simulation<2>&);
template std::string state_hash<3>(const Simulation<3>&);

}  // namespace perifrac
