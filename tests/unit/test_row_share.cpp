// The fluid's work share (comm/row_share.hpp) on one rank: every row is this rank's,
// a balance changes nothing, and the gather leaves the field as it is, so a serial run's
// sweeps are the same code with the whole range.
#include <gtest/gtest.h>

#include <vector>

#include "perifrac/neighbors/fluid_neighbors.hpp"
#include "perifrac/comm/row_share.hpp"

namespace perifrac {
namespace {

TEST(RowShare, OneRankOwnsEveryRowAndGathersNothing) {
  RowShare share(Communicator::world());
  EXPECT_FALSE(share.divided());
  share.balance({0, 5, 9, 20});
  EXPECT_EQ(share.rows(3), (std::pair<long, long>{0, 3}));
  std::vector<double> field = {1.5, -2.0, 3.25};
  share.gather(field);
  EXPECT_EQ(field, (std::vector<double>{1.5, -2.0, 3.25}));
}

TEST(RowShare, AVerletListWithTheShareKeepsEveryFamilyOnOneRank) {
  // Four points on a line, 1 m apart, horizon 1.5 m: the share of one rank filters every row.
  std::vector<Vec<2>> y = {Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(2, 0), Vec<2>(3, 0)};
  FluidVerletList<2> whole(1.5, 0.2), shared(1.5, 0.2);
  shared.share_rows(RowShare(Communicator::world()));
  const FluidFamily& a = whole.update(y);
  const FluidFamily& b = shared.update(y);
  EXPECT_EQ(a.offset, b.offset);
  EXPECT_EQ(a.partner, b.partner);
  EXPECT_EQ(b.bonds(), 6u);
}

}  // namespace
}  // namespace perifrac

namespace perifrac {
namespace {

TEST(RowShare, BlocksBalanceTheCandidatesNotTheRows) {
  // Rows of 10, 10, 10, 10, 30 and 30 entries, no row cost: half the work (50 of 100) has
  // gone before row 5 (70 >= 50 first at the end of row 4), so rank 1 takes the last row.
  const std::vector<std::int64_t> offset = {0, 10, 20, 30, 40, 70, 100};
  EXPECT_EQ(balanced_row_blocks(offset, 2, 0), (std::vector<std::int64_t>{0, 5, 6}));
  // Three ranks: thirds of 100 at 33 and 66: after rows 4 (40) and 5 (70).
  EXPECT_EQ(balanced_row_blocks(offset, 3, 0), (std::vector<std::int64_t>{0, 4, 5, 6}));
  // Every row costs the same when the entries are equal.
  EXPECT_EQ(balanced_row_blocks({0, 2, 4, 6, 8}, 2, 8), (std::vector<std::int64_t>{0, 2, 4}));
  // More ranks than rows: some blocks are empty, and every row is in exactly one.
  EXPECT_EQ(balanced_row_blocks({0, 1, 2}, 4, 0), (std::vector<std::int64_t>{0, 0, 1, 1, 2}));
}

}  // namespace
}  // namespace perifrac
