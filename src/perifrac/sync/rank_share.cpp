// A rank's share of the solid (rank_share.hpp).
#include "perifrac/sync/rank_share.hpp"

#include <algorithm>

namespace perifrac {

RankShare share_points(const std::vector<const BondFamilies*>& families, const std::vector<int>& owner,
                       int rank, int ranks) {
  const std::size_t n = owner.size();
  RankShare share;
  share.local_of_whole.assign(n, -1);
  std::vector<std::uint8_t> ghost(n, 0);
  // What each other rank needs of this one: the partners, owned here, of its points.
  std::vector<std::vector<Index>> needed_by(static_cast<std::size_t>(ranks));
  for (const BondFamilies* bonds : families) {
    if (bonds->points() == 0) continue;  // no precracks
    for (std::size_t i = 0; i < n; ++i) {
      const int q = owner[i];
      for (std::int64_t b = bonds->offset[i]; b < bonds->offset[i + 1]; ++b) {
        const Index j = bonds->partner[b];
        if (q == rank && owner[j] != rank) ghost[j] = 1;
        if (q != rank && owner[j] == rank) needed_by[q].push_back(j);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (owner[i] == rank) share.whole_of_local.push_back(static_cast<Index>(i));
  share.owned = share.whole_of_local.size();
  for (std::size_t i = 0; i < n; ++i)
    if (ghost[i]) share.whole_of_local.push_back(static_cast<Index>(i));
  for (std::size_t k = 0; k < share.whole_of_local.size(); ++k)
    share.local_of_whole[share.whole_of_local[k]] = static_cast<Index>(k);

  for (int q = 0; q < ranks; ++q) {
    if (q == rank) continue;
    std::vector<Index>& send = needed_by[q];
    std::sort(send.begin(), send.end());
    send.erase(std::unique(send.begin(), send.end()), send.end());
    std::vector<Index> receive;  // this rank's ghosts that q owns, in whole order
    for (std::size_t k = share.owned; k < share.whole_of_local.size(); ++k)
      if (owner[share.whole_of_local[k]] == q) receive.push_back(static_cast<Index>(k));
    if (send.empty() && receive.empty()) continue;
    for (Index& i : send) i = share.local_of_whole[i];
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
      local.intact.push_back(bonds.intact[b]);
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
