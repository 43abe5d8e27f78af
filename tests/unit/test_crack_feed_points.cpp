// The crack flow fed by the fluid's points (coupling.crack_feed: points,
// coupling/crack_mouths): water points in a well above a notch feed the notch's crack
// cells they touch; the mass those cells take leaves the points, so points + crack hold
// the fluid's mass to round-off, and the crack's own balance (injected = stored) holds.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "perifrac/app/simulation.hpp"
#include "perifrac/coupling/crack_mouths.hpp"
#include "perifrac/fluid/equation_of_state.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

// A confined PMMA block 104 x 75 mm (dx 4 mm) with a well 8 mm wide from its top face down
// to y = 0.041 and a 10 mm notch below it; the well's water is pushed down at 0.1 m/s
// (rate 8e-4 m^3/s through 8 mm), so no new slab is created within the run (one needs 4 mm).
std::string well_case(long steps, double buffer_bottom = 0.057) {
  return R"(dimension: 2
thickness: 1
discretization: {spacing: 0.004, horizon: 3}
materials:
  pmma: {model: lps, density: 1180, youngs_modulus: 2.8e9, poisson_ratio: 0.37,
         fracture_toughness: 1.88e6, fracture_calibration: lattice}
regions:
  well: {box: {min: [0.0475, 0.041], max: [0.0565, 0.2]}}
bodies:
  - {name: block, material: pmma, region: {difference: {base: {box: {min: [0, 0], max: [0.104, 0.075]}}, minus: [well]}}}
precracks:
  - segment: [[0.052, 0.042], [0.052, 0.031]]
boundary_conditions:
  - {name: top, region: {box: {min: [0, 0.071], max: [0.104, 0.075]}}, fixed: [y]}
  - {name: left, region: {box: {min: [0, 0], max: [0.008, 0.075]}}, body_force: [1.25e8, 0], ramp_steps: 500}
  - {name: right, region: {box: {min: [0.096, 0], max: [0.104, 0.075]}}, body_force: [-1.25e8, 0], ramp_steps: 500}
fluids:
  - name: water
    region: {box: {min: [0.0475, 0.041], max: [0.0565, 0.075]}}
    rho0: 1000
    sound_speed: 600
    viscosity: 1e-3
    C_l: 0.5
    C_q: 0.5
    inflow: {region: {box: {min: [0.0475, )" + std::to_string(buffer_bottom) + R"(], max: [0.0565, 0.2]}}, velocity: [0, -1], rate: 8e-4}
coupling: {crack_flow: lubrication, crack_feed: points, crack_inlet: [0.052, 0.041]}
time: {steps: )" + std::to_string(steps) + "}\n";
}

double point_mass(const Simulation<2>& sim) {
  double m = 0;
  for (double mass : sim.fluid()->points().mass) m += mass;
  return m;
}

TEST(CrackFeedPoints, PointsFeedTheCrackAndTheMassIsConserved) {
  const CaseSpec spec = read_case_text(well_case(4000), "well.yaml");
  Simulation<2> sim(spec);
  sim.initialise();
  const auto* crack = sim.crack_flow();
  ASSERT_NE(crack, nullptr);
  const std::size_t points = sim.fluid()->points().size();
  const double initial = point_mass(sim);
  std::size_t most_mouths = 0;
  for (long s = 0; s < sim.total_steps(); ++s) {
    sim.step();
    most_mouths = std::max(most_mouths, crack->mouth_cells());
    if (s % 250 != 0) continue;
    // Points + crack: the fluid's mass, to round-off (no slab is created: same points).
    ASSERT_EQ(sim.fluid()->points().size(), points);
    ASSERT_NEAR(point_mass(sim) + crack->stored_mass(), initial, 1e-12 * initial) << "step " << s;
    // The crack's balance: what it took from the points is what it stores.
    ASSERT_NEAR(crack->injected_mass(), crack->stored_mass(), 1e-12 * initial) << "step " << s;
  }
  EXPECT_GE(most_mouths, 1u);  // the notch's top cell touches the well's water
  // The water pushed into the well has gone into the notch: a real share of a point's mass.
  const double point = 1000.0 * 0.004 * 0.004;
  EXPECT_GT(crack->stored_mass(), 0.01 * point);
  EXPECT_GT(crack->fluid_reach(), 0.0);
}

// An inflow's buffer is a piston of one state (its points take the downstream slab's density
// each step), so mass taken from it would come back: with the whole well a buffer, nothing
// feeds the notch, and the fluid's mass is still the points' alone.
TEST(CrackFeedPoints, TheBufferDoesNotFeed) {
  const CaseSpec spec = read_case_text(well_case(1500, 0.041), "well.yaml");
  Simulation<2> sim(spec);
  sim.initialise();
  const auto* crack = sim.crack_flow();
  for (long s = 0; s < sim.total_steps(); ++s) {
    sim.step();
    ASSERT_EQ(crack->mouth_cells(), 0u) << "step " << s;
  }
  EXPECT_EQ(crack->stored_mass(), 0.0);
}

// CrackMouths alone: two feeders next to a mouth, one near empty (its density just above
// rho(p = 0)), one at 10 MPa. The mouth takes in proportion to what each holds above
// rho(p = 0), so the near-empty one does not go into tension while the other still has
// fluid to give; the mass taken is exactly the mass asked. Feeders at or below p = 0 hold
// no mouth.
// The default example's numerical water (rho0 1000, c0 600 m/s).
FluidMaterial test_water() {
  FluidMaterial water;
  water.rho0 = 1000;
  water.c0 = 600;
  return water;
}

TEST(CrackMouths, TakeFromEachFeederInProportionToWhatItCanGive) {
  const FluidMaterial water = test_water();
  FluidPoints<2> points;
  points.resize(2);
  const double rho_full = tait_density(water, 10e6), rho_low = tait_density(water, 1e4);
  points.position = {Vec<2>(0.0, 0.0), Vec<2>(0.004, 0.0)};
  points.density = {rho_low, rho_full};
  points.volume = {1.6e-5, 1.6e-5};
  points.mass = {rho_low * 1.6e-5, rho_full * 1.6e-5};
  for (auto& f : points.flags) f = 0;
  const CrackMouths<2> mouths(points, water, 0.006);
  const Vec<2> at(0.002, 0.0);
  ASSERT_TRUE(mouths.pressure(at).has_value());
  const double excess_low = points.mass[0] - water.rho0 * 1.6e-5;
  const double excess_full = points.mass[1] - water.rho0 * 1.6e-5;
  const double asked = 0.5 * (excess_low + excess_full);
  const double before = points.mass[0] + points.mass[1];
  mouths.take(points, {{at, asked}});
  EXPECT_NEAR(points.mass[0] + points.mass[1], before - asked, 1e-15 * before);
  EXPECT_NEAR(points.mass[0] - water.rho0 * 1.6e-5, 0.5 * excess_low, 1e-12 * before);
  EXPECT_GT(tait_pressure(water, points.density[0]), 0.0);  // equal shares: in tension
  // Both at p <= 0: nothing to give, no mouth.
  points.density = {water.rho0, 0.999 * water.rho0};
  const CrackMouths<2> dry(points, water, 0.006);
  EXPECT_FALSE(dry.pressure(at).has_value());
}

// What each mouth can take without drawing a feeder below rho(p = 0): its feeders' mass above
// it, a feeder of two mouths shared half and half.
TEST(CrackMouths, AvailableSharesAFeederAmongItsMouths) {
  const FluidMaterial water = test_water();
  FluidPoints<2> points;
  points.resize(3);
  const double v = 1.6e-5;
  points.position = {Vec<2>(0.0, 0.0), Vec<2>(0.004, 0.0), Vec<2>(0.008, 0.0)};
  points.density = {tait_density(water, 1e6), tait_density(water, 4e6), tait_density(water, 0.5e6)};
  points.volume = {v, v, v};
  for (std::size_t i = 0; i < 3; ++i) points.mass[i] = points.density[i] * v;
  for (auto& f : points.flags) f = 0;
  const CrackMouths<2> mouths(points, water, 0.003);
  std::vector<double> excess(3);
  for (std::size_t i = 0; i < 3; ++i) excess[i] = points.mass[i] - water.rho0 * v;
  const std::vector<double> can = mouths.available({Vec<2>(0.002, 0.0), Vec<2>(0.006, 0.0)});
  ASSERT_EQ(can.size(), 2u);
  EXPECT_NEAR(can[0], excess[0] + 0.5 * excess[1], 1e-15);
  EXPECT_NEAR(can[1], 0.5 * excess[1] + excess[2], 1e-15);
  // Alone, the middle point gives all it holds above rho(0) to the one mouth it feeds.
  EXPECT_NEAR(mouths.available({Vec<2>(0.002, 0.0)})[0], excess[0] + excess[1], 1e-15);
  // Both mouths take what they can: every point is left at rho(0), none below (with offers
  // not split, the middle one gave twice its share).
  mouths.take(points, {{Vec<2>(0.002, 0.0), can[0]}, {Vec<2>(0.006, 0.0), can[1]}});
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(points.density[i], water.rho0, 1e-9) << "point " << i;
}

// A pump ten times faster drives the notch open at breakdown faster than the few points at
// the well's bottom can fill it at their pressure: those mouths are then fed what their
// points hold above rho(0) instead (held, they drove the points to negative density in the
// 3D sandstone case, and into tension here), and points + crack still conserve the mass to
// round-off.
TEST(CrackFeedPoints, AMouthGivesNoMoreThanItsPointsHold) {
  std::string text = well_case(3000);
  text.replace(text.find("rate: 8e-4"), 10, "rate: 8e-3");
  const CaseSpec spec = read_case_text(text, "well.yaml");
  Simulation<2> sim(spec);
  sim.initialise();
  const auto* crack = sim.crack_flow();
  const double initial = point_mass(sim);
  const std::size_t points = sim.fluid()->points().size();
  std::size_t fed = 0;
  double lowest = 1e300;
  for (long s = 0; s < sim.total_steps(); ++s) {
    sim.step();
    fed = std::max(fed, crack->fed_mouth_cells());
    for (double rho : sim.fluid()->points().density) lowest = std::min(lowest, rho);
    if (sim.fluid()->points().size() == points) {  // before a new slab enters: the same points
      ASSERT_NEAR(point_mass(sim) + crack->stored_mass(), initial, 1e-12 * initial) << "step " << s;
    }
  }
  EXPECT_GE(fed, 1u);
  // Held at their pressure, the mouths drew a feeder to 0.9835 rho0 (-5.9 MPa at c0 600 m/s);
  // fed what they hold, the lowest point stays at 0.9943 rho0 (its own flow's tension).
  EXPECT_GT(lowest, 0.99 * 1000);
}

}  // namespace
}  // namespace perifrac
