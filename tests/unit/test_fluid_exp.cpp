// exp_nonpositive (the fluid influence's exp, vectorisable) against glibc's exp, and the
// bond weights it gives: symmetric bit for bit (omega_ij == omega_ji), which the
// antisymmetry of the pair forces relies on.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "fluid_test_support.hpp"
#include "perifrac/fluid/fluid_influence.hpp"
#include "perifrac/neighbors/fluid_neighbors.hpp"

namespace perifrac {
namespace {

TEST(FluidExp, WithinOneUlpOfGlibc) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> wide(-700.0, 0.0), family(-6.5, 0.0);
  for (int t = 0; t < 200000; ++t) {
    const double x = t % 2 ? wide(rng) : family(rng);
    const double want = std::exp(x);
    const double ulp = std::nextafter(want, 1.0) - want;
    ASSERT_LE(std::abs(exp_nonpositive(x) - want), ulp) << "x = " << x;
  }
  EXPECT_EQ(exp_nonpositive(0.0), 1.0);
  EXPECT_EQ(exp_nonpositive(-1000.0), 0.0);
  EXPECT_EQ(exp_nonpositive(-std::numeric_limits<double>::infinity()), 0.0);
}

TEST(FluidExp, BondWeightsSymmetricAndMatchTheInfluence) {
  FluidPoints<3> pts = testing::lattice_block<3>(9, 0.01, 0.2, 3u, 1000.0);
  FluidMaterial mat;
  const FluidInfluence influence = make_fluid_influence(mat, 0.01);
  FluidVerletList<3> list(mat.search_radius(0.01), 0.003);
  const FluidFamily& fam = list.update(pts.position);
  std::vector<double> omega;
  compute_bond_weights(pts.position, fam, influence, omega);
  ASSERT_EQ(omega.size(), fam.bonds());
  for (std::size_t i = 0; i < fam.points(); ++i)
    for (std::int64_t k = fam.offset[i]; k < fam.offset[i + 1]; ++k) {
      const Index j = fam.partner[k];
      const double r2 = (pts.position[j] - pts.position[i]).squaredNorm();
      EXPECT_NEAR(omega[k], std::exp(-r2 * influence.inv_width2), 1e-15);
      // The reverse bond j -> i carries the same weight, exactly.
      std::int64_t back = -1;
      for (std::int64_t m = fam.offset[j]; m < fam.offset[j + 1]; ++m)
        if (fam.partner[m] == static_cast<Index>(i)) back = m;
      ASSERT_GE(back, 0);
      EXPECT_EQ(omega[k], omega[back]);
    }
}

}  // namespace
}  // namespace perifrac
