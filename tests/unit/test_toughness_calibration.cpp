// The lattice calibration of s_c (solid/toughness_calibration): the table lookup and what
// make_material_law does with it. The table's values themselves are measurements
// (validation/crack_onset/measure_ratio.py); these tests check that they are used right.
#include <gtest/gtest.h>

#include "perifrac/solid/material_law.hpp"
#include "perifrac/solid/toughness_calibration.hpp"

namespace perifrac {
namespace {

MaterialSpec material_for(const ToughnessTableRow& row, FractureSpec::Calibration calibration) {
  MaterialSpec m;
  m.name = "rock";
  m.model = row.model;
  m.density = 2500;
  m.youngs_modulus = 1e10;
  m.poisson_ratio = row.model == SolidModel::pmb ? 0.25 : 0.3;
  m.bulk_modulus = m.youngs_modulus / (3 * (1 - 2 * m.poisson_ratio));
  m.shear_modulus = m.youngs_modulus / (2 * (1 + m.poisson_ratio));
  m.influence.kind = row.influence;
  m.fracture.kind = FractureSpec::Kind::toughness;
  m.fracture.value = 1e6;
  m.fracture.calibration = calibration;
  m.fracture.law = row.law;
  if (row.law == FractureSpec::Law::bilinear) m.fracture.softening_ratio = row.softening_ratio;
  return m;
}

TEST(ToughnessCalibration, TableIsNotEmptyAndRatiosArePlausible) {
  ASSERT_FALSE(toughness_table().empty());
  for (const auto& row : toughness_table()) {
    EXPECT_GT(row.ratio, 0.5);
    EXPECT_LT(row.ratio, 3.0);
  }
}

TEST(ToughnessCalibration, CalibratedCriticalStretchIsRawOverTheTableRatio) {
  const double dx = 1e-3;
  for (const auto& row : toughness_table()) {
    const double horizon = row.horizon_factor * dx;
    const MaterialLaw raw = make_material_law(material_for(row, FractureSpec::Calibration::none),
                                              row.dimension, horizon, 1.0, row.horizon_factor,
                                              row.lattice_angle_deg);
    const MaterialLaw cal = make_material_law(material_for(row, FractureSpec::Calibration::lattice),
                                              row.dimension, horizon, 1.0, row.horizon_factor,
                                              row.lattice_angle_deg);
    EXPECT_FALSE(raw.toughness_calibrated);
    EXPECT_DOUBLE_EQ(raw.toughness_ratio, 1.0);
    EXPECT_TRUE(cal.toughness_calibrated);
    EXPECT_DOUBLE_EQ(cal.critical_stretch_raw, raw.critical_stretch_raw);
    EXPECT_DOUBLE_EQ(cal.toughness_ratio, row.ratio);
    // (bilinear: both ends of the softening branch, s_0 and s_1, by the same beta)
    EXPECT_DOUBLE_EQ(cal.critical_stretch, raw.critical_stretch / row.ratio);
    EXPECT_DOUBLE_EQ(cal.softening_onset, raw.softening_onset / row.ratio);
  }
}

TEST(ToughnessCalibration, GivenCriticalStretchIsNeverCalibrated) {
  MaterialSpec m = material_for(toughness_table().front(), FractureSpec::Calibration::lattice);
  m.fracture.kind = FractureSpec::Kind::critical_stretch;
  m.fracture.value = 1e-3;
  const auto& row = toughness_table().front();
  const MaterialLaw law = make_material_law(m, row.dimension, 3e-3, 1.0, 3.0, 0.0);
  EXPECT_DOUBLE_EQ(law.critical_stretch, 1e-3);
  EXPECT_FALSE(law.toughness_calibrated);
}

ToughnessQuery lps_2d(double m, double angle) {
  ToughnessQuery q;
  q.model = SolidModel::lps;
  q.dimension = 2;
  q.influence = InfluenceKind::gaussian;
  q.horizon_factor = m;
  q.lattice_angle_deg = angle;
  return q;
}

TEST(ToughnessCalibration, InterpolatesBetweenMeasuredHorizonsAndFoldsTheAngle) {
  const double at3 = lattice_toughness_ratio(lps_2d(3, 0)).ratio;
  const double at4 = lattice_toughness_ratio(lps_2d(4, 0)).ratio;
  const ToughnessRatio mid = lattice_toughness_ratio(lps_2d(3.5, 0));
  ASSERT_TRUE(mid.error.empty()) << mid.error;
  EXPECT_NEAR(mid.ratio, 0.5 * (at3 + at4), 1e-12);
  // A square lattice repeats every 90 degrees and is symmetric about its diagonal.
  EXPECT_DOUBLE_EQ(lattice_toughness_ratio(lps_2d(3, 90)).ratio, at3);
  EXPECT_DOUBLE_EQ(lattice_toughness_ratio(lps_2d(3, 135)).ratio,
                   lattice_toughness_ratio(lps_2d(3, 45)).ratio);
  EXPECT_DOUBLE_EQ(lattice_toughness_ratio(lps_2d(3, -45)).ratio,
                   lattice_toughness_ratio(lps_2d(3, 45)).ratio);
}

TEST(ToughnessCalibration, OutsideTheTableIsAnErrorNotAGuess) {
  const ToughnessRatio far = lattice_toughness_ratio(lps_2d(8, 0));
  EXPECT_NE(far.error.find("outside the lattice calibration"), std::string::npos) << far.error;
  ToughnessQuery narrow = lps_2d(3, 0);
  narrow.influence_alpha = 0.3;
  EXPECT_NE(lattice_toughness_ratio(narrow).error.find("influence_alpha"), std::string::npos);
  MaterialSpec m = material_for(toughness_table().front(), FractureSpec::Calibration::lattice);
  EXPECT_THROW(make_material_law(m, toughness_table().front().dimension, 8e-3, 1.0, 8.0, 0.0),
               std::invalid_argument);
}

TEST(ToughnessCalibration, EachLawHasItsOwnRowsAndTheBilinearItsRatio) {
  // The bilinear law's rows are measured at one softening ratio: it is looked up there, and
  // another ratio is an error naming the measured one, not the brittle row.
  ToughnessQuery brittle = lps_2d(3, 0);
  ToughnessQuery bilinear = brittle;
  bilinear.law = FractureSpec::Law::bilinear;
  bilinear.softening_ratio = 4;
  const ToughnessRatio b = lattice_toughness_ratio(brittle), s = lattice_toughness_ratio(bilinear);
  ASSERT_TRUE(b.error.empty()) << b.error;
  ASSERT_TRUE(s.error.empty()) << s.error;
  EXPECT_NE(b.ratio, s.ratio);
  bilinear.softening_ratio = 6;
  const ToughnessRatio other = lattice_toughness_ratio(bilinear);
  EXPECT_NE(other.error.find("measured softening_ratio: 4"), std::string::npos) << other.error;
  // 3D: measured for LPS with the Gaussian influence at m = 3 only.
  ToughnessQuery bilinear_3d = bilinear;
  bilinear_3d.dimension = 3;
  bilinear_3d.softening_ratio = 4;
  const ToughnessRatio in_3d = lattice_toughness_ratio(bilinear_3d);
  ASSERT_TRUE(in_3d.error.empty()) << in_3d.error;
  EXPECT_NE(in_3d.ratio, lattice_toughness_ratio(bilinear).ratio);
  bilinear_3d.influence = InfluenceKind::constant;
  EXPECT_FALSE(lattice_toughness_ratio(bilinear_3d).error.empty());
}

}  // namespace
}  // namespace perifrac
