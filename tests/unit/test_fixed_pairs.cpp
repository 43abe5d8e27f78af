// Fixed pairs of the fluid's Verlet lists (FluidVerletList::fix_pairs,
// WallVerletList::fix_pairs), the mode of a fluid that is all held and follows the solid.
// On a lattice a pair three spacings apart lies exactly on the horizon (the search radius
// is delta (1 + 1e-9)); moved apart by far less than a spacing, a list filtered anew drops
// it, a fixed list keeps it, with its weight at the new distance.
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <vector>

#include "perifrac/neighbors/fluid_neighbors.hpp"
#include "perifrac/neighbors/wall_neighbors.hpp"

namespace perifrac {
namespace {

constexpr double kDx = 0.05, kHorizon = 3 * kDx * (1 + 1e-9);
const double kInvWidth2 = 1.0 / std::pow(0.4 * 3 * kDx, 2);

// Whether point i has partner j in `family`, and the weight of that bond.
bool has_partner(const FluidFamily& family, const std::vector<double>& weights, Index i, Index j,
                 double* weight = nullptr) {
  for (std::int64_t k = family.offset[i]; k < family.offset[i + 1]; ++k)
    if (family.partner[k] == j) {
      if (weight) *weight = weights[k];
      return true;
    }
  return false;
}

// Two points exactly three spacings apart, then moved apart by 1e-6 m.
std::vector<Vec<2>> pair_on_the_horizon(double apart) {
  return {Vec<2>(0.0, 0.0), Vec<2>(3 * kDx + apart, 0.0)};
}

TEST(FixedPairs, FluidListKeepsAPairThatLeavesTheHorizon) {
  for (const bool fixed : {false, true}) {
    FluidVerletList<2> list(kHorizon, 0.3 * kDx, kInvWidth2);
    if (fixed) list.fix_pairs();
    list.update(pair_on_the_horizon(0.0));
    ASSERT_TRUE(has_partner(list.family(), list.weights(), 0, 1));
    const std::vector<Vec<2>> moved = pair_on_the_horizon(1e-6);
    list.update(moved);
    double weight = 0;
    const bool kept = has_partner(list.family(), list.weights(), 0, 1, &weight);
    EXPECT_EQ(kept, fixed) << (fixed ? "fixed" : "filtered anew");
    if (kept) {
      EXPECT_DOUBLE_EQ(weight, std::exp(-(moved[1] - moved[0]).squaredNorm() * kInvWidth2));
      EXPECT_TRUE(has_partner(list.family(), list.weights(), 1, 0));  // still symmetric
    }
  }
}

TEST(FixedPairs, FluidListRebuildsWhenPointsAreAdded) {
  FluidVerletList<2> list(kHorizon, 0.3 * kDx, kInvWidth2);
  list.fix_pairs();
  list.update(pair_on_the_horizon(0.0));
  std::vector<Vec<2>> three = pair_on_the_horizon(0.0);
  three.emplace_back(kDx, 0.0);
  list.update(three);
  EXPECT_EQ(list.family().points(), 3u);
  EXPECT_TRUE(has_partner(list.family(), list.weights(), 2, 0));
  EXPECT_EQ(list.builds(), 2);
}

TEST(FixedPairs, FixedFluidListSurvivesACheckpoint) {
  FluidVerletList<2> list(kHorizon, 0.3 * kDx, kInvWidth2);
  list.fix_pairs();
  list.update(pair_on_the_horizon(0.0));
  const std::vector<Vec<2>> moved = pair_on_the_horizon(1e-6);
  list.update(moved);
  FluidVerletList<2> restored(kHorizon, 0.3 * kDx, kInvWidth2);
  restored.fix_pairs();
  // Copy the checkpointed state field by field, as a restart does.
  std::vector<Vec<2>> built_at;
  long builds = 0;
  bool valid = false;
  list.for_each_state([&](const char* name, auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::vector<Vec<2>>>) built_at = value;
    else if constexpr (std::is_same_v<std::decay_t<decltype(value)>, long>) builds = value;
    else if constexpr (std::is_same_v<std::decay_t<decltype(value)>, bool>) valid = value;
    (void)name;
  });
  restored.for_each_state([&](const char*, auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::vector<Vec<2>>>) value = built_at;
    else if constexpr (std::is_same_v<std::decay_t<decltype(value)>, long>) value = builds;
    else if constexpr (std::is_same_v<std::decay_t<decltype(value)>, bool>) value = valid;
  });
  restored.restored(moved);
  EXPECT_EQ(restored.family().partner, list.family().partner);
  EXPECT_EQ(restored.weights(), list.weights());
}

TEST(FixedPairs, WallListKeepsAPairThatLeavesTheHorizon) {
  for (const bool fixed : {false, true}) {
    WallVerletList<2> list(kHorizon, 0.3 * kDx, kInvWidth2);
    if (fixed) list.fix_pairs();
    const std::vector<Vec<2>> fluid = {Vec<2>(0.0, 0.0)};
    list.update(fluid, {Vec<2>(3 * kDx, 0.0), Vec<2>(kDx, 0.0)}, 2);
    ASSERT_TRUE(has_partner(list.family(), list.weights(), 0, 0));
    const std::vector<Vec<2>> solid = {Vec<2>(3 * kDx + 1e-6, 0.0), Vec<2>(kDx, 0.0)};
    list.update(fluid, solid, 2);
    double weight = 0;
    EXPECT_EQ(has_partner(list.family(), list.weights(), 0, 0, &weight), fixed);
    EXPECT_TRUE(has_partner(list.family(), list.weights(), 0, 1));
    if (fixed) {
      EXPECT_DOUBLE_EQ(weight, std::exp(-solid[0].squaredNorm() * kInvWidth2));
    }
  }
}

}  // namespace
}  // namespace perifrac
