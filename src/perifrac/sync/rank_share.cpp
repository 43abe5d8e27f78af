// A rank's share of the solid (rank_share.hpp).
#include "perifrac/sync/rank_share.hpp"

#include <algorithm>

namespace perifrac {

namespace {

// The points rank q holds: its own, the far ends of their families, and the sources of the
// images among them (mirror images, owner -1, made on each rank that needs them from their
// source; an image's source has a lower index, so one descending sweep closes the chains).
std::vector<std::uint8_t> held_by(int q, const std::vector<const BondFamilies*>& families,
                                  const std::vector<int>& owner, const std::vector<Index>& source_of) {
  const std::size_t n = owner.size();
  std::vector<std::uint8_t> held(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (owner[i] != q) continue;
    held[i] = 1;
    for (const BondFamilies* bonds : families)
      if (bonds->points() > i)
        for (std::int64_t b = bonds->offset[i]; b < bonds->offset[i + 1]; ++b) held[bonds->partner[b]] = 1;
  }
  for (std::size_t k = n; k-- > 0;)
    if (held[k] && !source_of.empty() && source_of[k] >= 0) held[source_of[k]] = 1;
  return held;
}

}  // namespace

RankShare share_points(const std::vector<const BondFamilies*>& families, const std::vector<int>& owner,
                       int rank, int ranks, const std::vector<Index>& source_of) {
  const std::size_t n = owner.size();
  RankShare share;
  share.local_of_whole.assign(n, -1);
  const std::vector<std::uint8_t> mine = held_by(rank, families, owner, source_of);
  for (std::size_t i = 0; i < n; ++i)
    if (owner[i] == rank) share.whole_of_local.push_back(static_cast<Index>(i));
  share.owned = share.whole_of_local.size();
  for (std::size_t i = 0; i < n; ++i)
    if (mine[i] && owner[i] != rank) share.whole_of_local.push_back(static_cast<Index>(i));
  for (std::size_t k = 0; k < share.whole_of_local.size(); ++k)
    share.local_of_whole[share.whole_of_local[k]] = static_cast<Index>(k);

  // What each other rank holds of this one's points, and the reverse, both in whole order.
  // (Every rank builds the whole store at set-up, so each can tell what the others hold:
  // O(ranks x bonds) at set-up, no exchange of index lists.)
  for (int q = 0; q < ranks; ++q) {
    if (q == rank) continue;
    const std::vector<std::uint8_t> theirs = held_by(q, families, owner, source_of);
    std::vector<Index> send, receive;
    for (std::size_t i = 0; i < n; ++i)
      if (theirs[i] && owner[i] == rank) send.push_back(share.local_of_whole[i]);
    for (std::size_t k = share.owned; k < share.whole_of_local.size(); ++k)
      if (owner[share.whole_of_local[k]] == q) receive.push_back(static_cast<Index>(k));
    if (send.empty() && receive.empty()) continue;
    share.halo.ranks.push_back(q);
    share.halo.send.push_back(std::move(send));
    share.halo.receive.push_back(std::move(receive));
  }
  return share;
}

void keep_share(BondFamilies& bonds, const RankShare& share) {
  if (bonds.points() == 0) return;
  BondFamilies local;
  const std::size_t count = share.whole_of_local.size();
  local.offset.assign(count + 1, 0);
  for (std::size_t k = 0; k < share.owned; ++k) {
    const Index i = share.whole_of_local[k];
    for (std::int64_t b = bonds.offset[i]; b < bonds.offset[i + 1]; ++b) {
      local.partner.push_back(share.local_of_whole[bonds.partner[b]]);  // always on this rank
      local.weight.push_back(bonds.weight[b]);
      if (!bonds.length.empty()) local.length.push_back(bonds.length[b]);
      local.intact.push_back(bonds.intact[b]);
      if (!bonds.peak_stretch.empty()) local.peak_stretch.push_back(bonds.peak_stretch[b]);
      if (!bonds.in_situ_stretch.empty()) local.in_situ_stretch.push_back(bonds.in_situ_stretch[b]);
    }
    local.offset[k + 1] = static_cast<std::int64_t>(local.partner.size());
  }
  for (std::size_t k = share.owned; k < count; ++k) local.offset[k + 1] = local.offset[k];
  bonds = std::move(local);
}

template <int D>
void keep_share(PointStore<D>& points, BondFamilies& bonds, const RankShare& share) {
  keep_share(bonds, share);
  points.permute(share.whole_of_local);
  points.owned = share.owned;
}

std::vector<Index> owned_local_indices(const std::vector<Index>& whole, const RankShare& share) {
  std::vector<Index> local;
  for (const Index i : whole) {
    const Index k = share.local_of_whole[i];
    if (k >= 0 && static_cast<std::size_t>(k) < share.owned) local.push_back(k);
  }
  return local;
}

template void keep_share<2>(PointStore<2>&, BondFamilies&, const RankShare&);
template void keep_share<3>(PointStore<3>&, BondFamilies&, const RankShare&);

}  // namespace perifrac
