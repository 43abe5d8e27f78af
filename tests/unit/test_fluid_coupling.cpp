// The fluid wired into Simulation (src/perifrac/coupling): a column at rest in a
// rigid tank stays at rest; fluid pushing on a free solid block conserves the
// total momentum (the reaction on the solid is equal and opposite); the guard.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "coupled_momentum_support.hpp"
#include "perifrac/app/simulation.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

const char* kTank = R"(dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - name: tank
    material: m
    rigid: true
    region:
      difference:
        base: {box: {min: [-0.03, -0.03], max: [0.13, 0.15]}}
        minus: [{box: {min: [0, 0], max: [0.1, 0.2]}}]
fluids:
  - {name: water, region: {box: {min: [0, 0], max: [0.1, 0.1]}}, rho0: 1000, sound_speed: 15,
     hydrostatic_initial: true, C_l: 2}
gravity: [0, -9.81]
time: {steps: 400}
)";

TEST(FluidCoupling, TankAtRestStaysAtRest) {
  const CaseSpec spec = read_case_text(kTank, "tank.yaml");
  Simulation<2> sim(spec);
  ASSERT_NE(sim.fluid(), nullptr);
  EXPECT_EQ(sim.fluid()->points().size(), 100u);
  sim.initialise();
  const double m0 = sim.fluid_report().mass;
  for (long s = 0; s < sim.total_steps(); ++s) sim.step();
  const FluidReport r = sim.fluid_report();
  EXPECT_EQ(r.penetrations, 0);
  EXPECT_DOUBLE_EQ(r.mass, m0);
  double vmax = 0, err = 0, n = 0;
  const auto& p = sim.fluid()->points();
  for (std::size_t i = 0; i < p.size(); ++i) {
    vmax = std::max(vmax, p.velocity[i].norm());
    if (p.position[i][1] < 0.07) {
      const double exact = 1000 * 9.81 * (0.1 - p.position[i][1]);
      err += std::pow(p.pressure[i] - exact, 2);
      n += 1;
    }
  }
  EXPECT_LT(vmax, 0.01 * std::sqrt(9.81 * 0.1));
  EXPECT_LT(std::sqrt(err / n) / (1000 * 9.81 * 0.1), 0.03);
}

// A free (non-rigid) solid block beside a pressurised fluid patch, no gravity:
// fluid + solid momentum stays at zero.
TEST(FluidCoupling, ReactionConservesMomentum) {
  for (const char* model : {"adami", "paper"}) {
    const std::string text = std::string(R"(dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e5, poisson_ratio: 0.25}}
bodies:
  - {name: block, material: m, region: {box: {min: [0.1, 0], max: [0.16, 0.1]}}}
fluids:
  - {name: water, region: {box: {min: [0, 0], max: [0.1, 0.1]}}, rho0: 1000, sound_speed: 10,
     background_pressure: 500, C_RF: 0.01}
coupling: {wall_model: )") + model + R"(}
time: {steps: 100}
)";
    Simulation<2> sim(read_case_text(text, "push.yaml"));
    const MomentumBalance m = run_and_balance_momentum(sim);
    SCOPED_TRACE(model);
    EXPECT_GT(m.solid[0], 1e-4);  // the block was pushed
    EXPECT_LT(m.balance.norm(), 1e-9 * m.solid.norm())
        << "pf " << m.fluid.transpose() << " ps " << m.solid.transpose();
  }
}

TEST(FluidCoupling, GuardNamesThePoint) {
  CaseSpec spec = read_case_text(kTank, "tank.yaml", {"time.dt=0.01"});
  Simulation<2> sim(spec);
  sim.initialise();
  try {
    for (long s = 0; s < 400; ++s) sim.step();
    FAIL() << "no NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("fluid"), std::string::npos) << e.what();
  }
}

// A fluid held at p (hold_pressure) under a solid block loads it only through the
// coupling: the total reaction is p x the contact width (the continuum limit of the
// Adami wall force, docs/coupling.md), and in a dynamic run held points keep density and
// position. The fluid overhangs the block by delta on each side, so the remaining error
// is the lattice's and the truncation at the block's corners.
TEST(FluidCoupling, HeldFluidLoadsTheSolidWithItsPressure) {
  const char* text = R"(dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e9, poisson_ratio: 0.25}}
bodies:
  - {name: block, material: m, region: {box: {min: [0, 0], max: [0.6, 0.1]}}}
fluids:
  - {name: water, region: {box: {min: [-0.03, -0.06], max: [0.63, 0]}}, rho0: 1000,
     sound_speed: 100, hold_pressure: 2e4}
time: {steps: 20}
)";
  Simulation<2> sim(read_case_text(text, "held.yaml"));
  sim.initialise();
  Vec<2> total = Vec<2>::Zero();
  for (std::size_t i = 0; i < sim.real_points(); ++i)
    total += sim.points().volume[i] * sim.points().force[i];
  const double expected = 2e4 * 0.6;  // p x width x thickness 1
  EXPECT_NEAR(total[1], expected, 0.03 * expected);
  EXPECT_NEAR(total[0], 0.0, 1e-9 * expected);  // symmetric about the block's centre line
  const auto& f = sim.fluid()->points();
  const std::vector<double> rho0 = f.density;
  for (long s = 0; s < sim.total_steps(); ++s) sim.step();
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_EQ(f.density[i], rho0[i]);
    EXPECT_EQ(f.velocity[i].norm(), 0.0);
  }
}

// A symmetry plane through the loaded block: the half model (its fluid reaching 2 delta
// across the plane, as the Sneddon case's share) must load the real half as the whole
// model loads that half. The images of the block stand for its other half and act as
// walls of the fluid (coupling.mirror_walls, the default); the images inside the fluid do
// not. Without them the fluid next to the plane has a truncated M and pushes harder.
double held_load_on_right_half(const std::string& extra, bool whole) {
  const std::string text = std::string(R"(dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e9, poisson_ratio: 0.25}}
bodies:
  - {name: block, material: m, region: {box: {min: [)") + (whole ? "0" : "0.3") +
                           R"(, 0], max: [0.6, 0.1]}}}
fluids:
  - {name: water, region: {box: {min: [)" + (whole ? "-0.03" : "0.24") +
                           R"(, -0.06], max: [0.63, 0]}}, rho0: 1000,
     sound_speed: 100, hold_pressure: 2e4}
time: {steps: 1}
)" + extra;
  Simulation<2> sim(read_case_text(text, "held_half.yaml"));
  sim.initialise();
  double total = 0;
  for (std::size_t i = 0; i < sim.real_points(); ++i)
    if (sim.points().reference[i][0] > 0.3) total += sim.points().volume[i] * sim.points().force[i][1];
  return total;
}

TEST(FluidCoupling, MirrorWallsMakeTheHalfModelLoadLikeTheWhole) {
  const double whole = held_load_on_right_half("", true);
  const std::string plane = "symmetry_planes: [{axis: x, position: 0.3}]\n";
  const double mirrored = held_load_on_right_half(plane, false);
  const double unmirrored = held_load_on_right_half(plane + "coupling: {mirror_walls: false}\n", false);
  // Measured: 1.000000000 with mirror walls, 1.006676 without.
  EXPECT_NEAR(mirrored / whole, 1.0, 1e-8) << "unmirrored " << unmirrored / whole;
  EXPECT_GT(std::abs(unmirrored / whole - 1.0), 1e-3);
}

}  // namespace
}  // namespace perifrac
