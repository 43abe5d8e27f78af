// The whole solid's view (sync/whole_solid_view.hpp): a rank's owned points, held in its own
// order, land at their whole-store indices with their exact bits; the velocity refresh
// leaves the rest as it was. On one rank the all-gather is the rank's own records, so a
// permuted local order stands for the ranks' shares.
#include <gtest/gtest.h>

#include <vector>

#include "perifrac/sync/whole_solid_view.hpp"

namespace perifrac {
namespace {

PointStore<2> whole_store(std::size_t n) {
  PointStore<2> points;
  points.resize(n);
  points.owned = n;
  for (std::size_t i = 0; i < n; ++i) {
    points.position[i] = Vec<2>(static_cast<double>(i), 0.5);
    points.volume[i] = 1.0 + static_cast<double>(i);
  }
  return points;
}

TEST(WholeSolidView, OwnedPointsLandAtTheirWholeIndicesBitForBit) {
  const PointStore<2> whole = whole_store(4);
  const std::vector<Index> owned_whole = {2, 0, 3, 1};  // local point k is whole point owned_whole[k]
  WholeSolidView<2> view(whole, MirrorLayers<2>(), owned_whole, Communicator::world());
  PointStore<2> local = whole_store(4);
  for (std::size_t k = 0; k < 4; ++k) {
    const double tag = 0.1 + static_cast<double>(owned_whole[k]);
    local.position[k] = Vec<2>(tag / 3.0, -tag);
    local.velocity[k] = Vec<2>(tag * 1e-7, 1.0 / tag);
    local.force[k] = Vec<2>(-tag * 1e9, tag);
    local.damage[k] = tag / 7.0;
  }
  view.refresh_velocities(local);
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t w = static_cast<std::size_t>(owned_whole[k]);
    EXPECT_EQ(view.store().velocity[w], local.velocity[k]);
    EXPECT_EQ(view.store().position[w], whole.position[w]) << "a velocity refresh moved point " << w;
    EXPECT_EQ(view.store().damage[w], 0.0);
  }
  view.refresh(local);
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t w = static_cast<std::size_t>(owned_whole[k]);
    EXPECT_EQ(view.store().position[w], local.position[k]);
    EXPECT_EQ(view.store().force[w], local.force[k]);
    EXPECT_EQ(view.store().damage[w], local.damage[k]);
    EXPECT_EQ(view.store().volume[w], whole.volume[w]);  // set-up data stays the whole store's
  }
}

TEST(WholeSolidView, RefusesSharesThatDoNotCoverTheWholeStore) {
  const PointStore<2> whole = whole_store(4);
  EXPECT_THROW(WholeSolidView<2>(whole, MirrorLayers<2>(), {0, 1, 2}, Communicator::world()), std::logic_error);
}

}  // namespace
}  // namespace perifrac
