// The crack's opening from the broken bonds (solid/crack_opening.hpp): two halves of a
// plate separated by a jump w across a precrack, under a uniform strain, must read w at
// every face point whatever w is against the spacing, with the normal across the crack;
// points off the crack read 0.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "perifrac/app/simulation.hpp"
#include "perifrac/io/case_reader.hpp"
#include "perifrac/solid/crack_opening.hpp"

namespace perifrac {
namespace {

// A plate [-0.5, 0.5]^2 cut through by a precrack at `angle` (degrees from x) through the
// origin, the lattice rotated with it: the lattice's nodes sit half a spacing off the
// origin (cell centres), so the crack runs between two rows of points.
std::string plate_with_crack(double angle_deg) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  return fmt::format(R"(dimension: 2
discretization: {{spacing: 0.05, lattice_angle: {0}}}
materials: {{m: {{density: 1, youngs_modulus: 1, poisson_ratio: 0.25}}}}
bodies: [{{name: plate, material: m, region: {{box: {{min: [-0.5, -0.5], max: [0.5, 0.5]}}}}}}]
precracks: [{{segment: [[{1}, {2}], [{3}, {4}]]}}]
time: {{steps: 0}}
)",
                     angle_deg, -2 * c, -2 * s, 2 * c, 2 * s);
}

// y = (I + E) X + w n H(X . n): a uniform strain E and the jump w on the +n side.
void open_crack(Simulation<2>& sim, double w, const Vec<2>& n) {
  Mat<2> E;
  E << 1e-3, 2e-4, 2e-4, -5e-4;
  auto& p = sim.points();
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.position[i] = p.reference[i] + E * p.reference[i];
    if (p.reference[i].dot(n) > 0) p.position[i] += w * n;
  }
}

void check_opening(double angle_deg, double w) {
  const CaseSpec spec = read_case_text(plate_with_crack(angle_deg), "crack.yaml");
  Simulation<2> sim(spec);
  const double a = angle_deg * std::numbers::pi / 180.0;
  const Vec<2> n(-std::sin(a), std::cos(a));
  open_crack(sim, w, n);
  const CrackOpening<2> crack = measure_crack_opening(sim.points(), sim.bonds(), sim.precrack_cut());
  const auto& p = sim.points();
  long faces = 0, interior_faces = 0;
  for (std::size_t i = 0; i < p.owned; ++i) {
    const double distance = p.reference[i].dot(n);  // from the crack
    if (!crack.face[i]) {
      EXPECT_EQ(crack.opening[i], 0.0);
      continue;
    }
    ++faces;
    // Every face point lies within a horizon of the crack.
    EXPECT_LT(std::abs(distance), spec.horizon() + 1e-9);
    const double side = distance > 0 ? -1.0 : 1.0;  // n points towards the other face
    // Away from the plate's edges (where the crack meets a free surface and the family is
    // cut off along it) the opening is w and the normal across the crack to round-off.
    const Vec<2> X = p.reference[i];
    // (a rotated lattice fills the box raggedly: one more spacing of margin)
    const double margin = 0.5 - spec.horizon() - spec.spacing;
    const bool interior = std::abs(X[0]) < margin && std::abs(X[1]) < margin;
    if (interior) {
      ++interior_faces;
      EXPECT_NEAR(crack.opening[i], w, 1e-9 * spec.spacing + 1e-9 * w) << X.transpose();
      EXPECT_GT(side * crack.normal[i].dot(n), 1 - 1e-12) << X.transpose();
    } else {
      // At an edge the one-sided family tilts the normal, and the opening reads w cos(tilt)
      // (measured: cos >= 0.94 on the axis-aligned lattice, >= 0.70 at the rotated one's
      // ragged corners).
      const double cosine = side * crack.normal[i].dot(n);
      EXPECT_GT(cosine, 0.5) << X.transpose();
      EXPECT_NEAR(crack.opening[i], w * cosine, 1e-9 * spec.spacing + 1e-9 * w) << X.transpose();
    }
  }
  EXPECT_GT(interior_faces, 2 * 10);
  EXPECT_GT(faces, 2 * 18);  // both faces along the 1 m crack (20 points a row)
}

TEST(CrackOpening, ReadsTheJumpFarBelowTheSpacing) { check_opening(0, 1e-6 * 0.05); }
TEST(CrackOpening, ReadsTheJumpAboveTheSpacing) { check_opening(0, 3 * 0.05); }
TEST(CrackOpening, RotatedCrackAndLattice) { check_opening(30, 2e-3); }

TEST(CrackOpening, IntactPlateHasNoCrack) {
  const std::string text = plate_with_crack(0);
  const CaseSpec spec = read_case_text(text.substr(0, text.find("precracks")) + "time: {steps: 0}\n",
                                       "intact.yaml");
  Simulation<2> sim(spec);
  open_crack(sim, 0, Vec<2>(0, 1));
  const CrackOpening<2> crack = measure_crack_opening(sim.points(), sim.bonds(), sim.precrack_cut());
  for (std::size_t i = 0; i < sim.points().owned; ++i) EXPECT_EQ(crack.face[i], 0);
}

// A crack made of broken bonds (as one grown by the fracture criterion) reads the same as
// the precrack's cut bonds.
TEST(CrackOpening, BrokenBondsMakeTheSameCrack) {
  const std::string text = plate_with_crack(0);
  const CaseSpec spec = read_case_text(text.substr(0, text.find("precracks")) + "time: {steps: 0}\n",
                                       "grown.yaml");
  Simulation<2> sim(spec);
  auto& p = sim.points();
  BondFamilies& bonds = sim.bonds();
  for (std::size_t i = 0; i < p.owned; ++i)
    for (std::int64_t k = bonds.offset[i]; k < bonds.offset[i + 1]; ++k)
      if (p.reference[i][1] * p.reference[bonds.partner[k]][1] < 0) bonds.intact[k] = 0;
  const double w = 0.4 * spec.spacing;
  open_crack(sim, w, Vec<2>(0, 1));
  const CrackOpening<2> crack = measure_crack_opening(p, bonds, sim.precrack_cut());
  long faces = 0;
  for (std::size_t i = 0; i < p.owned; ++i) {
    if (!crack.face[i] || std::abs(p.reference[i][0]) > 0.5 - spec.horizon() - 1e-9) continue;
    ++faces;
    EXPECT_NEAR(crack.opening[i], w, 1e-9 * spec.spacing);
  }
  EXPECT_GT(faces, 2 * 10);
}

// 3D: a cube cut through by a rectangle, opened by a jump along z under a uniform strain.
TEST(CrackOpening, ThreeDimensionalRectangle) {
  const CaseSpec spec = read_case_text(R"(dimension: 3
discretization: {spacing: 0.1}
materials: {m: {density: 1, youngs_modulus: 1, poisson_ratio: 0.25}}
bodies: [{name: cube, material: m, region: {box: {min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5]}}}]
precracks: [{rectangle: {corner: [-2, -2, 0], edge1: [4, 0, 0], edge2: [0, 4, 0]}}]
time: {steps: 0}
)",
                                       "cube.yaml");
  Simulation<3> sim(spec);
  auto& p = sim.points();
  Mat<3> E;
  E << 1e-3, 2e-4, 0, 2e-4, -5e-4, 1e-4, 0, 1e-4, 3e-4;
  const double w = 1e-4 * spec.spacing;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.position[i] = p.reference[i] + E * p.reference[i];
    if (p.reference[i][2] > 0) p.position[i][2] += w;
  }
  const CrackOpening<3> crack = measure_crack_opening(p, sim.bonds(), sim.precrack_cut());
  long faces = 0;
  const double margin = 0.5 - spec.horizon() - 1e-9;
  for (std::size_t i = 0; i < p.owned; ++i) {
    const Vec<3> X = p.reference[i];
    EXPECT_EQ(crack.face[i] != 0, std::abs(X[2]) < spec.horizon()) << X.transpose();
    if (!crack.face[i] || std::abs(X[0]) > margin || std::abs(X[1]) > margin) continue;
    ++faces;
    EXPECT_NEAR(crack.opening[i], w, 1e-9 * spec.spacing) << X.transpose();
    EXPECT_GT((X[2] > 0 ? -1.0 : 1.0) * crack.normal[i][2], 1 - 1e-12);
  }
  EXPECT_EQ(faces, 16 * 6);  // the 4 x 4 interior columns (|x|, |y| <= 0.15), three layers each side
}

}  // namespace
}  // namespace perifrac
