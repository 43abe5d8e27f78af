// The crack as cells of the crack flow (coupling/crack_cells.hpp): one cell per broken
// nearest-neighbour bond, their areas adding up to the crack's, their openings the jump,
// and a pressure in them loading each face with exactly p x area.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "perifrac/app/simulation.hpp"
#include "perifrac/coupling/crack_cells.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

constexpr double kThickness = 0.01;

// A plate [-0.5, 0.5]^2 (lattice at `lattice_deg`; its nodes are cell centres, half a
// spacing off the origin) cut by a straight precrack at `crack_deg` through (0, y0), long
// enough to cross the whole plate; y0 keeps the crack off the lattice's nodes.
CaseSpec plate(double lattice_deg, double crack_deg, double y0 = 0) {
  const double a = crack_deg * std::numbers::pi / 180.0;
  return read_case_text(
      fmt::format(R"(dimension: 2
thickness: {}
discretization: {{spacing: 0.05, lattice_angle: {}}}
materials: {{m: {{density: 1, youngs_modulus: 1, poisson_ratio: 0.25}}}}
bodies: [{{name: plate, material: m, region: {{box: {{min: [-0.5, -0.5], max: [0.5, 0.5]}}}}}}]
precracks: [{{segment: [[{}, {}], [{}, {}]]}}]
time: {{steps: 0}}
)",
                  kThickness, lattice_deg, -2 * std::cos(a), y0 - 2 * std::sin(a), 2 * std::cos(a),
                  y0 + 2 * std::sin(a)),
      "plate.yaml");
}

// y = X + w n on the +n side of the crack line through (0, y0).
void open(Simulation<2>& sim, double w, const Vec<2>& n, double y0 = 0) {
  auto& p = sim.points();
  for (std::size_t i = 0; i < p.size(); ++i)
    p.position[i] = p.reference[i] + ((p.reference[i] - Vec<2>(0, y0)).dot(n) > 0 ? w : 0.0) * n;
}

// The chord of a line at angle a near the origin inside [-0.5, 0.5]^2.
double chord(double a) { return 1.0 / std::max(std::abs(std::cos(a)), std::abs(std::sin(a))); }

void check_cells(double lattice_deg, double crack_deg, double y0, double area_tolerance) {
  const CaseSpec spec = plate(lattice_deg, crack_deg, y0);
  Simulation<2> sim(spec);
  const double a = crack_deg * std::numbers::pi / 180.0;
  const Vec<2> n(-std::sin(a), std::cos(a));
  const double w = 1e-5;
  open(sim, w, n, y0);
  CrackCells<2> crack;
  crack.build(sim.points(), sim.bonds(), sim.precrack_cut(), spec.spacing);
  double area = 0;
  for (const auto& cell : crack.cells) {
    area += cell.area;
    const Vec<2> X = cell.midpoint;
    if (std::abs(X[0]) < 0.5 - spec.horizon() - spec.spacing && std::abs(X[1]) < 0.5 - spec.horizon() - spec.spacing) {
      EXPECT_NEAR(std::abs(cell.normal.dot(n)), 1.0, 1e-12) << X.transpose();
      EXPECT_NEAR(cell.opening, w, 1e-12) << X.transpose();
    }
  }
  EXPECT_NEAR(area, chord(a) * kThickness, area_tolerance * kThickness)
      << crack.cells.size() << " cells";
}

TEST(CrackCells, AlongLatticeRowsTheAreasAddUpToTheCrack) { check_cells(0, 0, 0, 1e-12); }
// Off the lattice rows the crack crosses bonds of both directions; the areas still add up,
// to within the ends at the plate's edges (one spacing in all here).
TEST(CrackCells, DiagonalCrackOnASquareLattice) { check_cells(0, 45, 0.025, 0.05); }
// A rotated lattice fills the axis-aligned plate raggedly: the body ends up to a spacing
// short of each edge along the crack (measured: 1.1 spacings in all).
TEST(CrackCells, CrackAlongARotatedLattice) { check_cells(30, 30, 0, 0.1); }

TEST(CrackCells, PressureLoadsEachFaceWithPTimesItsArea) {
  const CaseSpec spec = plate(0, 0);
  Simulation<2> sim(spec);
  open(sim, 1e-4, Vec<2>(0, 1));
  CrackCells<2> crack;
  crack.build(sim.points(), sim.bonds(), sim.precrack_cut(), spec.spacing);
  const double p = 3e6;
  std::vector<double> pressure(crack.cells.size(), p);
  const auto& pts = sim.points();
  std::vector<Vec<2>> force(pts.size(), Vec<2>::Zero());
  crack.add_pressure_forces(pressure, pts, force);
  Vec<2> upper = Vec<2>::Zero(), total = Vec<2>::Zero();
  for (std::size_t i = 0; i < pts.owned; ++i) {
    total += force[i] * pts.volume[i];
    if (pts.reference[i][1] > 0) upper += force[i] * pts.volume[i];
  }
  EXPECT_NEAR(upper[1], p * 1.0 * kThickness, 1e-12 * p * kThickness);  // p x length x thickness
  EXPECT_NEAR(upper[0], 0.0, 1e-12 * p * kThickness);
  EXPECT_NEAR(total.norm(), 0.0, 1e-12 * p * kThickness);
}

// A face point that has lost every bond is a fragment loose in the crack, surrounded by the
// fluid: the cells' pressures leave it alone (they would push it off with nothing to hold
// it), while its intact neighbours across those cells are still pushed.
TEST(CrackCells, PressureLeavesAPointWithNoIntactBondUnloaded) {
  const CaseSpec spec = plate(0, 0);
  Simulation<2> sim(spec);
  open(sim, 1e-4, Vec<2>(0, 1));
  auto& pts = sim.points();
  std::size_t loose = 0;
  for (std::size_t i = 0; i < pts.owned; ++i)
    if ((pts.reference[i] - Vec<2>(0.025, 0.025)).norm() < (pts.reference[loose] - Vec<2>(0.025, 0.025)).norm())
      loose = i;
  BondFamilies& bonds = sim.bonds();
  for (std::int64_t k = bonds.offset[loose]; k < bonds.offset[loose + 1]; ++k) {
    bonds.intact[k] = 0;
    const Index j = bonds.partner[k];
    for (std::int64_t b = bonds.offset[j]; b < bonds.offset[j + 1]; ++b)
      if (bonds.partner[b] == static_cast<Index>(loose)) bonds.intact[b] = 0;
  }
  CrackCells<2> crack;
  crack.build(pts, bonds, sim.precrack_cut(), spec.spacing);
  std::size_t detached = 0, cells_of_loose = 0;
  for (std::size_t row = 0; row < crack.faces.size(); ++row) {
    detached += crack.faces.detached[row];
    EXPECT_EQ(crack.faces.detached[row] != 0, crack.faces.local[row] == static_cast<Index>(loose));
  }
  EXPECT_EQ(detached, 1u);
  for (const auto& c : crack.cells)
    if (crack.faces.local[c.i] == static_cast<Index>(loose) || crack.faces.local[c.j] == static_cast<Index>(loose))
      ++cells_of_loose;
  EXPECT_EQ(cells_of_loose, 4u);  // its four nearest bonds, the one across the crack among them
  std::vector<double> pressure(crack.cells.size(), 3e6);
  std::vector<Vec<2>> force(pts.size(), Vec<2>::Zero());
  crack.add_pressure_forces(pressure, pts, force);
  EXPECT_EQ(force[loose].norm(), 0.0);
  for (const auto& c : crack.cells) {  // every other end of its cells is pushed
    const Index i = crack.faces.local[c.i], j = crack.faces.local[c.j];
    if (i == static_cast<Index>(loose)) {
      EXPECT_GT(force[j].norm(), 0.0);
    }
    if (j == static_cast<Index>(loose)) {
      EXPECT_GT(force[i].norm(), 0.0);
    }
  }
}

// The network of the cells carries the crack flow: held at p at one end, closed elsewhere,
// the crack fills to a uniform p, and the stored mass is rho(p) w x area.
TEST(CrackCells, NetworkFillsToAUniformPressure) {
  const CaseSpec spec = plate(0, 0);
  Simulation<2> sim(spec);
  const double w = 2e-4;
  open(sim, w, Vec<2>(0, 1));
  CrackCells<2> crack;
  crack.build(sim.points(), sim.bonds(), sim.precrack_cut(), spec.spacing);
  FluidMaterial water;
  water.mu = 1e-3;
  CrackFlow flow(water, crack.network(spec.spacing, spec.thickness, 0.0), 0.0);
  std::size_t mouth = 0;
  for (std::size_t k = 0; k < crack.cells.size(); ++k)
    if (crack.cells[k].midpoint[0] < crack.cells[mouth].midpoint[0]) mouth = k;
  const double p = 2e6;
  flow.fix_pressure(static_cast<Index>(mouth), p);
  for (int s = 0; s < 5; ++s) flow.step(1.0);
  for (std::size_t k = 0; k < crack.cells.size(); ++k) EXPECT_NEAR(flow.pressure()[k], p, 1e-9 * p);
  const double stored = flow.stored_mass();
  const double expected = flow.density(static_cast<Index>(mouth)) * w * (1.0 - spec.spacing) * kThickness;
  EXPECT_NEAR(stored, expected, 1e-9 * expected);  // every cell but the mouth, spacing wide each
}

// With a symmetry plane the bond lists also cover the mirror images (more entries than owned
// points); the precrack's cut bonds between owned points must still become cells: a crack
// along y = 0 across the half plate x >= 0, from the plane x = 0 to the free edge.
TEST(CrackCells, CutBondsBecomeCellsBesideASymmetryPlane) {
  const CaseSpec spec = read_case_text(
      fmt::format(R"(dimension: 2
thickness: {}
discretization: {{spacing: 0.05}}
materials: {{m: {{density: 1, youngs_modulus: 1, poisson_ratio: 0.25}}}}
bodies: [{{name: plate, material: m, region: {{box: {{min: [0, -0.5], max: [0.5, 0.5]}}}}}}]
precracks: [{{segment: [[-0.2, 0], [0.7, 0]]}}]
symmetry_planes: [{{axis: x, position: 0}}]
time: {{steps: 0}}
)",
                  kThickness),
      "half_plate.yaml");
  Simulation<2> sim(spec);
  ASSERT_GT(sim.precrack_cut().offset.size(), sim.points().owned + 1);  // the images have lists too
  const double w = 1e-5;
  open(sim, w, Vec<2>(0, 1));
  CrackCells<2> crack;
  crack.build(sim.points(), sim.bonds(), sim.precrack_cut(), spec.spacing);
  ASSERT_EQ(crack.cells.size(), 10u);  // the columns x = 0.025 ... 0.475
  double area = 0;
  for (const auto& cell : crack.cells) {
    area += cell.area;
    // Beyond a horizon from the plane (open() moved the owned points, not their images).
    if (cell.midpoint[0] > spec.horizon() + spec.spacing && cell.midpoint[0] < 0.5 - spec.horizon() - spec.spacing) {
      EXPECT_NEAR(cell.opening, w, 1e-12) << cell.midpoint.transpose();
    }
  }
  EXPECT_NEAR(area, 0.5 * kThickness, 1e-12 * kThickness);
}

}  // namespace
}  // namespace perifrac
