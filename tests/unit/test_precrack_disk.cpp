// A 3D disk (penny) precrack cuts exactly the bonds whose crossing of its plane lies inside
// its rim, by half on the rim.
#include <gtest/gtest.h>

#include "perifrac/solid/bond_builder.hpp"

namespace perifrac {
namespace {

PrecrackSpec disk(double radius) {
  PrecrackSpec p;
  p.a = Vec3(0, 0, 0);
  p.edge1 = Vec3(0, 0, 1);
  p.radius = radius;
  return p;
}

TEST(PrecrackDisk, CutsInsideTheRimOnly) {
  const PrecrackSpec crack = disk(1.0);
  EXPECT_DOUBLE_EQ(precrack_cut_share(Vec3(0.5, 0.5, -0.1), Vec3(0.5, 0.5, 0.1), crack, 3), 1.0);
  EXPECT_DOUBLE_EQ(precrack_cut_share(Vec3(0.8, 0.8, -0.1), Vec3(0.8, 0.8, 0.1), crack, 3), 0.0);
  // Same side of the plane: never cut, however close to the centre.
  EXPECT_DOUBLE_EQ(precrack_cut_share(Vec3(0, 0, 0.1), Vec3(0.1, 0, 0.2), crack, 3), 0.0);
  // Through the rim: half.
  EXPECT_DOUBLE_EQ(precrack_cut_share(Vec3(1.0, 0, -0.1), Vec3(1.0, 0, 0.1), crack, 3), 0.5);
  // Slanted: the crossing point decides (x = 0.95 inside, 1.05 outside).
  EXPECT_DOUBLE_EQ(precrack_cut_share(Vec3(0.9, 0, -0.1), Vec3(1.0, 0, 0.1), crack, 3), 1.0);
  EXPECT_DOUBLE_EQ(precrack_cut_share(Vec3(1.0, 0, -0.1), Vec3(1.1, 0, 0.1), crack, 3), 0.0);
}

TEST(PrecrackDisk, AnyOrientation) {
  PrecrackSpec crack = disk(0.5);
  crack.a = Vec3(1, 2, 3);
  crack.edge1 = Vec3(1, 1, 0).normalized();
  const Vec3 n = crack.edge1;
  EXPECT_DOUBLE_EQ(precrack_cut_share(crack.a - 0.1 * n, crack.a + 0.1 * n, crack, 3), 1.0);
  const Vec3 along(0, 0, 0.6);  // in the plane, beyond the rim
  EXPECT_DOUBLE_EQ(precrack_cut_share(crack.a + along - 0.1 * n, crack.a + along + 0.1 * n, crack, 3), 0.0);
}

}  // namespace
}  // namespace perifrac
