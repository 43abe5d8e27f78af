// A rank's share (sync/rank_share.hpp): owned points first and ghosts after, each in the
// whole store's order; families renumbered but in their order; halo plans that match
// between the two sides of every pair of ranks.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "perifrac/sync/rank_share.hpp"

namespace perifrac {
namespace {

// A chain of n points, each bonded to its neighbours within `reach` (both halves stored).
BondFamilies chain(int n, int reach) {
  BondFamilies bonds;
  bonds.offset.push_back(0);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - reach); j <= std::min(n - 1, i + reach); ++j)
      if (j != i) {
        bonds.partner.push_back(j);
        bonds.weight.push_back(static_cast<float>(1 + i * 100 + j));
        bonds.intact.push_back(static_cast<std::uint8_t>((i + j) % 5 != 0));
      }
    bonds.offset.push_back(static_cast<std::int64_t>(bonds.partner.size()));
  }
  return bonds;
}

TEST(RankShare, OwnedThenGhostsAndFamiliesInTheirOrder) {
  const BondFamilies whole = chain(12, 2);
  const std::vector<int> owner = {0, 0, 1, 1, 1, 0, 0, 2, 2, 2, 1, 0};
  const RankShare share = share_points({&whole}, owner, 1, 3);
  EXPECT_EQ(share.owned, 4u);
  EXPECT_EQ(share.whole_of_local, (std::vector<Index>{2, 3, 4, 10, 0, 1, 5, 6, 8, 9, 11}));
  BondFamilies local = whole;
  keep_share(local, share);
  ASSERT_EQ(local.points(), share.whole_of_local.size());
  for (std::size_t k = 0; k < share.owned; ++k) {
    const Index i = share.whole_of_local[k];
    ASSERT_EQ(local.offset[k + 1] - local.offset[k], whole.offset[i + 1] - whole.offset[i]);
    for (std::int64_t b = 0; b < local.offset[k + 1] - local.offset[k]; ++b) {
      EXPECT_EQ(share.whole_of_local[local.partner[local.offset[k] + b]], whole.partner[whole.offset[i] + b]);
      EXPECT_EQ(local.weight[local.offset[k] + b], whole.weight[whole.offset[i] + b]);
      EXPECT_EQ(local.intact[local.offset[k] + b], whole.intact[whole.offset[i] + b]);
    }
  }
  for (std::size_t k = share.owned; k < share.whole_of_local.size(); ++k)
    EXPECT_EQ(local.offset[k + 1], local.offset[k]) << "a ghost has no family of its own";
}

TEST(RankShare, HaloPlansAgreeBetweenRanks) {
  const BondFamilies whole = chain(30, 3);
  std::vector<int> owner(30);
  for (int i = 0; i < 30; ++i) owner[i] = (i * 7) % 4;  // scattered: every rank meets every other
  std::vector<RankShare> shares;
  for (int r = 0; r < 4; ++r) shares.push_back(share_points({&whole}, owner, r, 4));
  for (int r = 0; r < 4; ++r)
    for (std::size_t k = 0; k < shares[r].halo.ranks.size(); ++k) {
      const int q = shares[r].halo.ranks[k];
      const auto& other = shares[q].halo;
      const auto at = std::find(other.ranks.begin(), other.ranks.end(), r);
      ASSERT_NE(at, other.ranks.end());
      const std::size_t m = static_cast<std::size_t>(at - other.ranks.begin());
      // What r sends to q is, point for point, what q receives from r.
      ASSERT_EQ(shares[r].halo.send[k].size(), other.receive[m].size());
      for (std::size_t p = 0; p < other.receive[m].size(); ++p)
        EXPECT_EQ(shares[r].whole_of_local[shares[r].halo.send[k][p]],
                  shares[q].whole_of_local[other.receive[m][p]]);
    }
  // Every ghost is received exactly once.
  for (int r = 0; r < 4; ++r) {
    std::vector<int> received(shares[r].whole_of_local.size(), 0);
    for (const auto& list : shares[r].halo.receive)
      for (const Index g : list) ++received[g];
    for (std::size_t k = 0; k < received.size(); ++k) EXPECT_EQ(received[k], k < shares[r].owned ? 0 : 1);
  }
}

TEST(RankShare, BoundaryListsKeepOwnedPointsOnly) {
  const BondFamilies whole = chain(8, 1);
  const std::vector<int> owner = {0, 0, 0, 0, 1, 1, 1, 1};
  const RankShare share = share_points({&whole}, owner, 1, 2);
  EXPECT_EQ(owned_local_indices({0, 3, 4, 6}, share), (std::vector<Index>{0, 2}));  // 3 is a ghost
}

}  // namespace
}  // namespace perifrac
