// The bilinear softening law (fracture_law: bilinear): the force factor along the branch,
// the stretches make_material_law derives, and the law's work per bond, which must equal the
// brittle bond's so that G_c is unchanged (tests/verification/test_fracture_energy.cpp
// checks the same on a whole crack plane).
#include <gtest/gtest.h>

#include <cmath>

#include "perifrac/solid/bond_breaking.hpp"
#include "perifrac/solid/material_law.hpp"

namespace perifrac {
namespace {

MaterialSpec rock(FractureSpec::Law law, double ratio) {
  MaterialSpec m;
  m.name = "rock";
  m.model = SolidModel::lps;
  m.density = 2500;
  m.youngs_modulus = 1e10;
  m.poisson_ratio = 0.3;
  m.bulk_modulus = m.youngs_modulus / (3 * (1 - 2 * m.poisson_ratio));
  m.shear_modulus = m.youngs_modulus / (2 * (1 + m.poisson_ratio));
  m.fracture.kind = FractureSpec::Kind::toughness;
  m.fracture.value = 1e6;
  m.fracture.calibration = FractureSpec::Calibration::none;
  m.fracture.law = law;
  m.fracture.softening_ratio = ratio;
  return m;
}

TEST(SofteningLaw, FactorIsOneBeforeTheOnsetAndZeroAtTheEnd) {
  EXPECT_DOUBLE_EQ(softening_factor(0.0, 1e-3, 4e-3), 1.0);
  EXPECT_DOUBLE_EQ(softening_factor(1e-3, 1e-3, 4e-3), 1.0);
  EXPECT_DOUBLE_EQ(softening_factor(4e-3, 1e-3, 4e-3), 0.0);
  EXPECT_DOUBLE_EQ(softening_factor(5e-3, 1e-3, 4e-3), 0.0);
}

TEST(SofteningLaw, LoadingFollowsTheDescendingLine) {
  // On loading (peak = s) the force g s falls linearly from s_0 at s_0 to 0 at s_1.
  const double s0 = 1e-3, s1 = 6e-3;
  for (double s = s0; s <= s1; s += 2.5e-4)
    EXPECT_NEAR(softening_factor(s, s0, s1) * s, s0 * (s1 - s) / (s1 - s0), 1e-15) << "s = " << s;
}

TEST(SofteningLaw, UnloadingFollowsTheSecant) {
  // Below its peak the bond is linear with the secant stiffness g(peak): g s / s = g.
  const double s0 = 1e-3, s1 = 6e-3, peak = 3e-3;
  const double g = softening_factor(peak, s0, s1);
  EXPECT_GT(g, 0.0);
  EXPECT_LT(g, 1.0);
  EXPECT_DOUBLE_EQ(g, s0 / peak * (s1 - peak) / (s1 - s0));
}

TEST(SofteningLaw, WorkToBreakABondEqualsTheBrittleBonds) {
  // The area under c g(s) s from 0 to s_1, per unit c: s_0 s_1 / 2, the brittle s_c^2 / 2.
  const MaterialLaw brittle = make_material_law(rock(FractureSpec::Law::brittle, 8), 2, 3e-3, 1.0, 3.0, 0.0);
  for (double ratio : {2.0, 4.0, 8.0, 16.0}) {
    const MaterialLaw law = make_material_law(rock(FractureSpec::Law::bilinear, ratio), 2, 3e-3, 1.0, 3.0, 0.0);
    ASSERT_TRUE(law.softens());
    EXPECT_NEAR(law.critical_stretch / law.softening_onset, ratio, 1e-12 * ratio);
    EXPECT_NEAR(law.softening_onset * law.critical_stretch, brittle.critical_stretch * brittle.critical_stretch,
                1e-12 * brittle.critical_stretch * brittle.critical_stretch);
    EXPECT_DOUBLE_EQ(law.critical_stretch_raw, brittle.critical_stretch);
    const int n = 200000;
    const double h = law.critical_stretch / n;
    double work = 0;
    for (int k = 0; k < n; ++k) {
      const double s = (k + 0.5) * h;
      work += softening_factor(s, law.softening_onset, law.critical_stretch) * s * h;
    }
    EXPECT_NEAR(work, 0.5 * brittle.critical_stretch * brittle.critical_stretch,
                1e-6 * brittle.critical_stretch * brittle.critical_stretch)
        << "ratio " << ratio;
  }
}

TEST(SofteningLaw, BrittleLawDoesNotSoften) {
  const MaterialLaw law = make_material_law(rock(FractureSpec::Law::brittle, 8), 2, 3e-3, 1.0, 3.0, 0.0);
  EXPECT_FALSE(law.softens());
  EXPECT_DOUBLE_EQ(law.softening_onset, 0.0);
}

}  // namespace
}  // namespace perifrac
