// The fluid -> solid Verlet list (wall families) against brute force while both point
// sets move, and the Gaussian weights that the Verlet filters compute.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "perifrac/fluid/fluid_influence.hpp"
#include "perifrac/neighbors/fluid_neighbors.hpp"
#include "perifrac/neighbors/wall_neighbors.hpp"
#include "point_cloud_support.hpp"

namespace perifrac {
namespace {

using testing::displace;
using testing::random_cloud;

// Sorted (partner, weight) rows of a wall family.
using Row = std::vector<std::pair<Index, double>>;

template <int D>
std::vector<Row> brute_force_walls(const std::vector<Vec<D>>& fluid, const std::vector<Vec<D>>& solid,
                                   std::size_t solid_count, double horizon, double inv_width2) {
  std::vector<Row> rows(fluid.size());
  for (std::size_t i = 0; i < fluid.size(); ++i)
    for (std::size_t w = 0; w < solid_count; ++w) {
      const double r2 = (solid[w] - fluid[i]).squaredNorm();
      if (r2 <= horizon * horizon) rows[i].emplace_back(static_cast<Index>(w), std::exp(-r2 * inv_width2));
    }
  return rows;
}

template <int D>
void expect_walls_match(const WallVerletList<D>& list, const std::vector<Vec<D>>& fluid,
                        const std::vector<Vec<D>>& solid, std::size_t solid_count, double horizon,
                        double inv_width2) {
  const std::vector<Row> brute = brute_force_walls<D>(fluid, solid, solid_count, horizon, inv_width2);
  const FluidFamily& f = list.family();
  ASSERT_EQ(f.points(), fluid.size());
  ASSERT_EQ(list.weights().size(), f.bonds());
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    Row row;
    for (std::int64_t k = f.offset[i]; k < f.offset[i + 1]; ++k)
      row.emplace_back(f.partner[k], list.weights()[k]);
    std::sort(row.begin(), row.end());
    ASSERT_EQ(row.size(), brute[i].size()) << "fluid point " << i;
    for (std::size_t m = 0; m < row.size(); ++m) {
      EXPECT_EQ(row[m].first, brute[i][m].first);
      EXPECT_NEAR(row[m].second, brute[i][m].second, 1e-15);
    }
  }
}

template <int D>
void check_wall_list(unsigned seed) {
  std::mt19937 rng(seed);
  const double horizon = 0.15, skin = 0.3 * horizon, inv_width2 = 1.0 / (0.4 * horizon * 0.4 * horizon);
  std::vector<Vec<D>> fluid = random_cloud<D>(400, 1.0, rng);
  std::vector<Vec<D>> solid = random_cloud<D>(500, 1.0, rng);
  const std::size_t real = 450;  // the last 50 stand for mirror images: never partners
  WallVerletList<D> list(horizon, skin, inv_width2);
  list.update(fluid, solid, real);
  const std::vector<Vec<D>> solid_built = solid;
  expect_walls_match<D>(list, fluid, solid, real, horizon, inv_width2);
  EXPECT_EQ(list.builds(), 1);
  // Both sets move a little (each below skin/2 in all): kept and exact.
  for (int step = 0; step < 3; ++step) {
    displace<D>(fluid, 0.15 * skin, rng);
    displace<D>(solid, 0.15 * skin, rng);
    list.update(fluid, solid, real);
    expect_walls_match<D>(list, fluid, solid, real, horizon, inv_width2);
  }
  EXPECT_EQ(list.builds(), 1);
  // One solid point over skin/2: rebuilt; one fluid point over skin/2: rebuilt.
  solid[7] = solid_built[7];
  solid[7][0] += 0.6 * skin;
  EXPECT_TRUE(list.needs_rebuild(fluid, solid, real));
  list.update(fluid, solid, real);
  expect_walls_match<D>(list, fluid, solid, real, horizon, inv_width2);
  EXPECT_EQ(list.builds(), 2);
  EXPECT_FALSE(list.needs_rebuild(fluid, solid, real));
  fluid[3][1] -= 0.6 * skin;
  EXPECT_TRUE(list.needs_rebuild(fluid, solid, real));
  list.update(fluid, solid, real);
  EXPECT_EQ(list.builds(), 3);
  // A different count of real solid points or of fluid points: rebuilt.
  list.update(fluid, solid, real - 10);
  expect_walls_match<D>(list, fluid, solid, real - 10, horizon, inv_width2);
  EXPECT_EQ(list.builds(), 4);
  fluid.resize(390);
  list.update(fluid, solid, real - 10);
  expect_walls_match<D>(list, fluid, solid, real - 10, horizon, inv_width2);
  EXPECT_EQ(list.builds(), 5);
}

TEST(WallVerletList, MatchesBruteForceWhileBothSetsMove2D) { check_wall_list<2>(21); }
TEST(WallVerletList, MatchesBruteForceWhileBothSetsMove3D) { check_wall_list<3>(22); }

// Mirror images (the solid points from solid_count on) with image_cover > 0: partners
// unless a fluid point lies within image_cover of them; the rule is re-judged at a rebuild.
TEST(WallVerletList, UncoveredImagesArePartnersCoveredOnesAreNot) {
  const double horizon = 0.3, cover = 0.05;
  std::vector<Vec<2>> fluid = {Vec<2>(0.0, 0.0), Vec<2>(0.2, 0.0)};
  // Real point 0; image 1 on top of fluid point 1 (covered); image 2 free.
  std::vector<Vec<2>> solid = {Vec<2>(0.1, 0.1), Vec<2>(0.2, 0.01), Vec<2>(0.0, -0.1)};
  auto partners = [](const FluidFamily& f, std::size_t i) {
    std::vector<Index> row(f.partner.begin() + f.offset[i], f.partner.begin() + f.offset[i + 1]);
    std::sort(row.begin(), row.end());
    return row;
  };
  WallVerletList<2> with(horizon, 0.05, 1.0, cover);
  with.update(fluid, solid, 1);
  EXPECT_EQ(partners(with.family(), 0), (std::vector<Index>{0, 2}));
  EXPECT_EQ(partners(with.family(), 1), (std::vector<Index>{0, 2}));
  WallVerletList<2> without(horizon, 0.05, 1.0, 0.0);
  without.update(fluid, solid, 1);
  EXPECT_EQ(partners(without.family(), 0), (std::vector<Index>{0}));
  // The fluid point leaves image 1 (a move over skin/2 forces a rebuild): now a partner.
  fluid[1] = Vec<2>(0.2, 0.2);
  with.update(fluid, solid, 1);
  EXPECT_EQ(with.builds(), 2);
  EXPECT_EQ(partners(with.family(), 1), (std::vector<Index>{0, 1}));
  EXPECT_EQ(partners(with.family(), 0), (std::vector<Index>{0, 1, 2}));
}

TEST(WallVerletList, NoSolidAndNoFluid) {
  WallVerletList<3> list(1.0, 0.2, 1.0);
  std::vector<Vec<3>> fluid(3, Vec<3>::Zero()), solid;
  EXPECT_EQ(list.update(fluid, solid, 0).bonds(), 0u);
  EXPECT_EQ(list.family().points(), 3u);
  fluid.clear();
  solid.assign(2, Vec<3>::Zero());
  EXPECT_EQ(list.update(fluid, solid, 2).bonds(), 0u);
  EXPECT_THROW(WallVerletList<2>(1.0, 0.0), std::invalid_argument);
}

// The weights the fluid filter computes are those of compute_bond_weights, bit for bit
// (same |Y|^2 rounding, same exp), and omega_ij == omega_ji.
TEST(FluidVerletList, FilterWeightsEqualBondWeightsExactly) {
  std::mt19937 rng(5);
  std::vector<Vec<3>> p = random_cloud<3>(800, 1.0, rng);
  const FluidInfluence influence{0.2, 1.0 / (0.08 * 0.08)};
  FluidVerletList<3> list(influence.horizon, 0.05, influence.inv_width2);
  for (int step = 0; step < 2; ++step) {
    const FluidFamily& fam = list.update(p);
    std::vector<double> omega;
    compute_bond_weights<3>(p, fam, influence, omega);
    ASSERT_EQ(list.weights().size(), omega.size());
    for (std::size_t k = 0; k < omega.size(); ++k) ASSERT_EQ(list.weights()[k], omega[k]) << k;
    displace<3>(p, 0.01, rng);
  }
  const FluidFamily& fam = list.family();
  for (std::size_t i = 0; i < fam.points(); ++i)
    for (std::int64_t k = fam.offset[i]; k < fam.offset[i + 1]; ++k) {
      const Index j = fam.partner[k];
      for (std::int64_t m = fam.offset[j]; m < fam.offset[j + 1]; ++m)
        if (fam.partner[m] == static_cast<Index>(i)) {
          EXPECT_EQ(list.weights()[k], list.weights()[m]);
        }
    }
}

}  // namespace
}  // namespace perifrac
