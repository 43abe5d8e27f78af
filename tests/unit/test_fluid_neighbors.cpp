// The fluid's Verlet list against brute force, in 2D and 3D.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "perifrac/neighbors/fluid_neighbors.hpp"
#include "brute_force_support.hpp"
#include "point_cloud_support.hpp"

namespace perifrac {
namespace {

using testing::displace;
using testing::random_cloud;

std::vector<std::vector<Index>> sorted_families(const FluidFamily& f) {
  std::vector<std::vector<Index>> out(f.points());
  for (std::size_t i = 0; i < f.points(); ++i) {
    out[i].assign(f.partner.begin() + f.offset[i], f.partner.begin() + f.offset[i + 1]);
    std::sort(out[i].begin(), out[i].end());
  }
  return out;
}

template <int D>
void expect_matches_brute_force(const FluidFamily& family, const std::vector<Vec<D>>& p,
                                double horizon) {
  const std::vector<std::vector<Index>> brute = reference::brute_force_families<D>(p, horizon);
  ASSERT_EQ(family.points(), p.size());
  std::size_t bonds = 0;
  for (const auto& row : brute) bonds += row.size();
  EXPECT_EQ(family.bonds(), bonds);
  EXPECT_EQ(sorted_families(family), brute);
}

template <int D>
void check_verlet_list(std::size_t n, double side, double horizon, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Vec<D>> p = random_cloud<D>(n, side, rng);
  const double skin = 0.3 * horizon;
  FluidVerletList<D> list(horizon, skin);
  expect_matches_brute_force<D>(list.update(p), p, horizon);
  EXPECT_EQ(list.builds(), 1);
  // Candidates hold everything within horizon + skin.
  expect_matches_brute_force<D>(list.candidates(), p, horizon + skin);

  // Small moves (each below skin/2): the candidates are kept, the family is exact.
  for (int step = 0; step < 3; ++step) {
    displace<D>(p, 0.16 * skin, rng);  // 3 steps * 0.16 skin < skin / 2
    expect_matches_brute_force<D>(list.update(p), p, horizon);
    EXPECT_EQ(list.builds(), 1) << "rebuilt although no point moved skin/2";
  }
  // A large move: rebuilt, exact again.
  displace<D>(p, 2.0 * skin, rng);
  EXPECT_TRUE(list.needs_rebuild(p));
  expect_matches_brute_force<D>(list.update(p), p, horizon);
  EXPECT_EQ(list.builds(), 2);
  // One point moving just over skin/2 triggers a rebuild on its own.
  p[n / 2][0] += 0.51 * skin;
  EXPECT_TRUE(list.needs_rebuild(p));
  expect_matches_brute_force<D>(list.update(p), p, horizon);
  EXPECT_EQ(list.builds(), 3);
  // Symmetric: j in B_i iff i in B_j.
  const auto fam = sorted_families(list.family());
  for (std::size_t i = 0; i < fam.size(); ++i)
    for (Index j : fam[i])
      EXPECT_TRUE(std::binary_search(fam[j].begin(), fam[j].end(), static_cast<Index>(i)));
  // Fewer points: rebuilt.
  p.resize(n - 7);
  expect_matches_brute_force<D>(list.update(p), p, horizon);
  EXPECT_EQ(list.builds(), 4);
  list.invalidate();
  expect_matches_brute_force<D>(list.update(p), p, horizon);
  EXPECT_EQ(list.builds(), 5);
}

TEST(FluidVerletList, MatchesBruteForce2D) { check_verlet_list<2>(700, 1.0, 0.11, 11); }
TEST(FluidVerletList, MatchesBruteForce3D) { check_verlet_list<3>(900, 1.0, 0.19, 12); }

TEST(FluidVerletList, LatticeAtExactlyTheHorizonIsSymmetric) {
  // A lattice whose bonds sit exactly at the horizon: both sides or neither.
  std::vector<Vec<2>> p;
  const double dx = 0.1;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) p.emplace_back(0.3 + i * dx, -0.2 + j * dx);
  FluidVerletList<2> list(3 * dx * (1 + 1e-9), 0.3 * dx);
  const auto fam = sorted_families(list.update(p));
  const std::size_t centre = 5 * 12 + 5;  // (5, 5): all 28 lattice neighbours with |k| <= 3
  EXPECT_EQ(fam[centre].size(), 28u);
  for (std::size_t i = 0; i < fam.size(); ++i)
    for (Index j : fam[i])
      EXPECT_TRUE(std::binary_search(fam[j].begin(), fam[j].end(), static_cast<Index>(i)));
}

TEST(FluidVerletList, EmptyAndSinglePoint) {
  FluidVerletList<3> list(1.0, 0.2);
  std::vector<Vec<3>> p;
  EXPECT_EQ(list.update(p).bonds(), 0u);
  EXPECT_EQ(list.family().points(), 0u);
  p.push_back(Vec<3>::Zero());
  EXPECT_EQ(list.update(p).bonds(), 0u);
  EXPECT_EQ(list.family().points(), 1u);
  EXPECT_THROW(FluidVerletList<2>(1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace perifrac
