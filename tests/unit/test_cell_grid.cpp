// The cell-grid radius search must find exactly the brute-force neighbour sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "perifrac/neighbors/cell_grid.hpp"

namespace perifrac {
namespace {

template <int D>
void compare_with_brute_force(int count, double extent, double radius, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-0.3 * extent, extent);
  std::vector<Vec<D>> points(count);
  for (auto& p : points)
    for (int d = 0; d < D; ++d) p[d] = coordinate(rng);
  // A few points exactly on cell faces and duplicates, the awkward cases.
  points[0] = Vec<D>::Zero();
  points[1] = Vec<D>::Constant(radius);
  points[2] = points[1];
  CellGrid<D> grid(points, radius);
  long total = 0;
  for (int i = 0; i < count; ++i) {
    std::vector<Index> found;
    grid.for_each_within(points[i], radius, [&](Index j) { found.push_back(j); });
    std::sort(found.begin(), found.end());
    std::vector<Index> expected;
    for (int j = 0; j < count; ++j)
      if ((points[j] - points[i]).squaredNorm() <= radius * radius) expected.push_back(j);
    ASSERT_EQ(found, expected) << "point " << i;
    total += static_cast<long>(found.size());
  }
  EXPECT_GT(total, 5L * count) << "the test must exercise real neighbourhoods";
}

TEST(CellGrid, MatchesBruteForce2D) { compare_with_brute_force<2>(3000, 1.0, 0.05, 1); }
TEST(CellGrid, MatchesBruteForce3D) { compare_with_brute_force<3>(3000, 1.0, 0.12, 2); }
TEST(CellGrid, MatchesBruteForceFlat3D) { compare_with_brute_force<3>(2000, 0.2, 0.1, 3); }

TEST(CellGrid, SortedOrderIsAPermutationGroupedByCell) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> coordinate(0, 1);
  std::vector<Vec<3>> points(1000);
  for (auto& p : points) p = Vec<3>(coordinate(rng), coordinate(rng), coordinate(rng));
  CellGrid<3> grid(points, 0.1);
  std::vector<Index> order = grid.sorted_order();
  std::vector<Index> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(sorted[i], i);
  for (std::size_t k = 1; k < order.size(); ++k)
    EXPECT_LE(grid.cell_of(points[order[k - 1]]), grid.cell_of(points[order[k]]));
}

}  // namespace
}  // namespace perifrac
