#include "perifrac/contact/contact_ghosts.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <limits>
#include <numeric>

namespace perifrac {

namespace {

// What a ghost brings at a rebuild (its bytes copied whole; padding is never read).
struct GhostRecord {
  std::int64_t global_id;
  std::array<double, 3> built_at;
  double volume;
  std::int32_t material;
  std::int32_t body;
  std::uint8_t flags;
};

template <int D>
double squared_distance_to_box(const Vec<D>& p, const Vec<D>& lo, const Vec<D>& hi) {
  double d2 = 0;
  for (int d = 0; d < D; ++d) {
    const double below = lo[d] - p[d], above = p[d] - hi[d];
    const double out = std::max({below, above, 0.0});
    d2 += out * out;
  }
  return d2;
}

}  // namespace

template <int D>
void ContactGhosts<D>::gather(const PointStore<D>& points, const std::vector<Index>& members,
                              const std::vector<Vec<D>>& member_built_at, double reach,
                              const Communicator& comm) {
  global_id.clear();
  built_at.clear();
  position.clear();
  volume.clear();
  material.clear();
  body.clear();
  flags.clear();
  ranks_.clear();
  send_.clear();
  slot_.clear();
  if (!comm.distributed()) return;
  const int ranks = comm.size(), me = comm.rank();

  // Every rank's box of build positions: (has members, lo, hi), doubles as their bits.
  const std::size_t stride = 1 + 2 * D;
  std::vector<std::int64_t> mine(stride, 0);
  if (!member_built_at.empty()) {
    Vec<D> lo = member_built_at[0], hi = member_built_at[0];
    for (const Vec<D>& p : member_built_at) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    mine[0] = 1;
    for (int d = 0; d < D; ++d) {
      mine[1 + d] = std::bit_cast<std::int64_t>(lo[d]);
      mine[1 + D + d] = std::bit_cast<std::int64_t>(hi[d]);
    }
  }
  const std::vector<std::int64_t> boxes = comm.all_gather(mine);

  std::vector<std::vector<Index>> send_to(static_cast<std::size_t>(ranks));
  const double reach2 = reach * reach;
  for (int q = 0; q < ranks; ++q) {
    const std::int64_t* box = &boxes[static_cast<std::size_t>(q) * stride];
    if (q == me || box[0] == 0) continue;
    Vec<D> lo, hi;
    for (int d = 0; d < D; ++d) {
      lo[d] = std::bit_cast<double>(box[1 + d]);
      hi[d] = std::bit_cast<double>(box[1 + D + d]);
    }
    for (std::size_t m = 0; m < members.size(); ++m)
      if (squared_distance_to_box<D>(member_built_at[m], lo, hi) <= reach2) send_to[q].push_back(static_cast<Index>(m));
  }
  // Who sends how many to whom: a ranks x ranks table (small: ranks are few per run).
  std::vector<std::int64_t> counts(static_cast<std::size_t>(ranks));
  for (int q = 0; q < ranks; ++q) counts[q] = static_cast<std::int64_t>(send_to[q].size());
  const std::vector<std::int64_t> table = comm.all_gather(counts);

  std::vector<std::vector<char>> sends, receives;
  for (int q = 0; q < ranks; ++q) {
    const std::int64_t incoming = table[static_cast<std::size_t>(q) * ranks + me];
    if (q == me || (send_to[q].empty() && incoming == 0)) continue;
    ranks_.push_back(q);
    std::vector<char> bytes(send_to[q].size() * sizeof(GhostRecord));
    for (std::size_t r = 0; r < send_to[q].size(); ++r) {
      const Index m = send_to[q][r];
      const Index i = members[m];
      GhostRecord record{};
      record.global_id = points.global_id[i];
      for (int d = 0; d < D; ++d) record.built_at[d] = member_built_at[m][d];
      record.volume = points.volume[i];
      record.material = points.material[i];
      record.body = points.body[i];
      record.flags = points.flags[i];
      std::memcpy(bytes.data() + r * sizeof(GhostRecord), &record, sizeof record);
    }
    sends.push_back(std::move(bytes));
    receives.emplace_back(static_cast<std::size_t>(incoming) * sizeof(GhostRecord));
    send_.push_back(std::move(send_to[q]));
  }
  comm.exchange(ranks_, sends, receives);

  // The ghosts in global-id order; slot_ remembers where each received record went.
  std::vector<GhostRecord> records;
  std::vector<std::pair<std::size_t, std::size_t>> origin;  // (neighbour k, record r)
  for (std::size_t k = 0; k < receives.size(); ++k) {
    const std::size_t n = receives[k].size() / sizeof(GhostRecord);
    for (std::size_t r = 0; r < n; ++r) {
      GhostRecord record;
      std::memcpy(&record, receives[k].data() + r * sizeof(GhostRecord), sizeof record);
      records.push_back(record);
      origin.emplace_back(k, r);
    }
  }
  std::vector<std::size_t> order(records.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return records[a].global_id < records[b].global_id; });
  slot_.resize(receives.size());
  for (std::size_t k = 0; k < receives.size(); ++k) slot_[k].resize(receives[k].size() / sizeof(GhostRecord));
  for (std::size_t g = 0; g < order.size(); ++g) {
    const GhostRecord& record = records[order[g]];
    global_id.push_back(record.global_id);
    Vec<D> at;
    for (int d = 0; d < D; ++d) at[d] = record.built_at[d];
    built_at.push_back(at);
    position.push_back(at);
    volume.push_back(record.volume);
    material.push_back(record.material);
    body.push_back(record.body);
    flags.push_back(record.flags);
    slot_[origin[order[g]].first][origin[order[g]].second] = g;
  }
}

template <int D>
void ContactGhosts<D>::refresh(const PointStore<D>& points, const std::vector<Index>& members,
                               const Communicator& comm) {
  if (ranks_.empty()) return;
  constexpr std::size_t record = D * sizeof(double);
  std::vector<std::vector<char>> sends(ranks_.size()), receives(ranks_.size());
  for (std::size_t k = 0; k < ranks_.size(); ++k) {
    sends[k].resize(send_[k].size() * record);
    for (std::size_t r = 0; r < send_[k].size(); ++r)
      std::memcpy(sends[k].data() + r * record, points.position[members[send_[k][r]]].data(), record);
    receives[k].resize(slot_[k].size() * record);
  }
  comm.exchange(ranks_, sends, receives);
  for (std::size_t k = 0; k < ranks_.size(); ++k)
    for (std::size_t r = 0; r < slot_[k].size(); ++r)
      std::memcpy(position[slot_[k][r]].data(), receives[k].data() + r * record, record);
}

template <int D>
std::size_t ContactGhosts<D>::bytes() const {
  std::size_t total = global_id.capacity() * sizeof(std::int64_t) +
                      (built_at.capacity() + position.capacity()) * sizeof(Vec<D>) +
                      volume.capacity() * sizeof(double) +
                      (material.capacity() + body.capacity()) * sizeof(std::int32_t) + flags.capacity();
  for (const auto& list : send_) total += list.capacity() * sizeof(Index);
  for (const auto& list : slot_) total += list.capacity() * sizeof(std::size_t);
  return total;
}

template class ContactGhosts<2>;
template class ContactGhosts<3>;

}  // namespace perifrac
