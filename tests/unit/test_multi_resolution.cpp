// Bodies and fluids at their own spacings (issue 18): the lattice plan, the wall samples
// on the fluid's lattice against brute force, and the momentum of fluid + solid across
// spacings.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "coupled_momentum_support.hpp"
#include "perifrac/app/simulation.hpp"
#include "perifrac/geometry/lattice.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

// A free block at `block_spacing` beside a pressurised fluid patch at 0.01 m, no gravity.
std::string push_case(double block_spacing, const char* sampling) {
  return std::string(R"(dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e5, poisson_ratio: 0.25}}
bodies:
  - {name: block, material: m, region: {box: {min: [0.1, 0], max: [0.16, 0.1]}}, spacing: )") +
         std::to_string(block_spacing) + R"(}
fluids:
  - {name: water, region: {box: {min: [0, 0], max: [0.1, 0.1]}}, rho0: 1000, sound_speed: 10,
     background_pressure: 500, C_RF: 0.01}
coupling: {wall_sampling: )" + sampling + R"(}
time: {steps: 100}
)";
}

TEST(MultiResolution, LawPerMaterialAndHorizon) {
  const CaseSpec spec = read_case_text(push_case(0.005, "fluid_lattice"), "push.yaml");
  Simulation<2> sim(spec);
  const LatticePlan& plan = sim.lattice_plan();
  ASSERT_EQ(plan.bodies.size(), 1u);
  EXPECT_EQ(plan.bodies[0].spacing, 0.005);
  EXPECT_DOUBLE_EQ(plan.bodies[0].horizon, 0.015);
  ASSERT_EQ(sim.laws().size(), 2u);  // m at the case's lattice, and m at the block's
  EXPECT_EQ(plan.bodies[0].law, 1);
  EXPECT_EQ(plan.law_material[1], 0);
  EXPECT_EQ(sim.real_points(), 12u * 20u);
  for (std::size_t i = 0; i < sim.real_points(); ++i) {
    EXPECT_DOUBLE_EQ(sim.points().volume[i], 0.005 * 0.005);
    EXPECT_EQ(sim.points().material[i], 1);
  }
  // The micromodulus scales with the horizon: c ~ 1/delta^3 in 2D.
  EXPECT_NEAR(sim.laws()[1].pmb_c / sim.laws()[0].pmb_c, 8.0, 1e-9);
}

// The wall samples of a block at 0.02 (coarser) and at 0.005 (finer) than the fluid's
// 0.01: the fluid lattice's nodes in the block, each once, of the fluid's cell volume,
// each inside its parent's cell; the wall families are every sample within the fluid's
// horizon of each fluid point (brute force).
TEST(MultiResolution, WallSamplesAreTheFluidLatticeInTheBody) {
  for (const double spacing : {0.02, 0.005}) {
    SCOPED_TRACE(spacing);
    CaseSpec spec = read_case_text(push_case(spacing, "fluid_lattice"), "push.yaml",
                                   {"bodies.0.region={box: {min: [0.1, 0], max: [0.18, 0.1]}}"});
    Simulation<2> sim(spec);
    sim.initialise();
    const WallCoupling<2>& walls = *sim.wall_coupling();
    const WallSamples<2>& s = walls.walls();
    ASSERT_EQ(s.size(), 8u * 10u);  // the fluid lattice's 8 x 10 nodes in 0.08 x 0.1
    double volume = 0;
    for (std::size_t w = 0; w < s.size(); ++w) {
      const Vec<2> at = sim.points().reference[s.parent[w]] + s.offset[w];
      const Vec<2> cell = at / 0.01 - Vec<2>::Constant(0.5);  // integer on the fluid lattice
      EXPECT_NEAR(cell[0], std::round(cell[0]), 1e-9);
      EXPECT_NEAR(cell[1], std::round(cell[1]), 1e-9);
      EXPECT_LE(s.offset[w].cwiseAbs().maxCoeff(), 0.5 * spacing + 1e-12);
      EXPECT_DOUBLE_EQ(s.volume[w], 1e-4);
      volume += s.volume[w];
    }
    EXPECT_NEAR(volume, 0.08 * 0.1, 1e-12);
    const auto& fluid = sim.fluid()->points();
    const FluidFamily& family = walls.families();
    const double delta = sim.fluid()->influence().horizon;
    for (std::size_t i = 0; i < fluid.size(); ++i) {
      std::vector<Index> expected, got;
      for (std::size_t w = 0; w < s.size(); ++w) {
        const Vec<2> y = sim.points().position[s.parent[w]] + s.offset[w];
        if ((y - fluid.position[i]).squaredNorm() <= delta * delta) expected.push_back(static_cast<Index>(w));
      }
      for (std::int64_t k = family.offset[i]; k < family.offset[i + 1]; ++k) got.push_back(family.partner[k]);
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, expected) << "fluid point " << i;
    }
  }
}

// Fluid + solid momentum stays at zero across spacings, with either wall sampling (the
// reaction of a sample goes to its parent).
TEST(MultiResolution, ReactionConservesMomentumAcrossSpacings) {
  for (const double spacing : {0.015, 0.005})
    for (const char* sampling : {"fluid_lattice", "solid_points"}) {
      SCOPED_TRACE(std::string(sampling) + " " + std::to_string(spacing));
      Simulation<2> sim(read_case_text(push_case(spacing, sampling), "push.yaml",
                                       {"bodies.0.region={box: {min: [0.1, 0], max: [0.16, 0.105]}}"}));
      const MomentumBalance m = run_and_balance_momentum(sim);
      EXPECT_GT(m.solid[0], 1e-4);  // the block was pushed
      EXPECT_LT(m.balance.norm(), 1e-9 * m.solid.norm())
          << "pf " << m.fluid.transpose() << " ps " << m.solid.transpose();
    }
}

// A coarse disk (0.03 against the fluid's 0.01): its cells make a staircase that leaves
// nodes of the disk in no cell. fluid_lattice samples every fluid lattice node of the disk
// once, each moving with a point of the disk within two of its spacings;
// fluid_lattice_cells only those in the cells (fewer: fails if the gap nodes were kept).
TEST(MultiResolution, WallSamplesFillACurvedBodysRegion) {
  const std::string text = R"(dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e5, poisson_ratio: 0.25}}
bodies:
  - {name: disk, material: m, region: {cylinder: {center: [0.3, 0.15], radius: 0.1}}, spacing: 0.03}
fluids:
  - {name: water, region: {box: {min: [0, 0], max: [0.18, 0.1]}}, rho0: 1000, sound_speed: 10}
time: {steps: 1}
)";
  LatticeSpec fluid_lattice;
  fluid_lattice.spacing = 0.01;
  const CaseSpec base = read_case_text(text, "disk.yaml");
  const std::size_t region_nodes = fill_region(*base.bodies[0].region, fluid_lattice).size();
  std::size_t samples[2] = {0, 0};
  for (const int mode : {0, 1}) {
    const std::string sampling = mode == 0 ? "fluid_lattice" : "fluid_lattice_cells";
    Simulation<2> sim(read_case_text(text, "disk.yaml", {"coupling.wall_sampling=" + sampling}));
    sim.initialise();
    const WallSamples<2>& s = sim.wall_coupling()->walls();
    std::set<std::pair<long, long>> nodes;
    for (std::size_t w = 0; w < s.size(); ++w) {
      const Vec<2> at = sim.points().reference[s.parent[w]] + s.offset[w];
      EXPECT_TRUE(base.bodies[0].region->contains(to3<2>(at), 2, 1e-9));
      EXPECT_LE(s.offset[w].norm(), 2 * 0.03 + 1e-12);
      nodes.insert({std::lround(at[0] / 0.01 - 0.5), std::lround(at[1] / 0.01 - 0.5)});
    }
    EXPECT_EQ(nodes.size(), s.size());  // no node twice
    samples[mode] = s.size();
  }
  EXPECT_EQ(samples[0], region_nodes);
  EXPECT_LT(samples[1], region_nodes);
}

}  // namespace
}  // namespace perifrac
