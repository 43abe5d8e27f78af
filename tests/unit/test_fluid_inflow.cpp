// The inflow boundary (src/perifrac/fluid/fluid_inflow): points are created at the
// injected rate, prescribed points move at exactly the inflow velocity, points leave the
// buffer and go free, a rotated lattice repeats its slab by the right period, and the
// damage_front probe; a volume-rate source (inflow rate) in 2D and 3D; a drained in-situ
// phase holds the fluid and the piston.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "perifrac/app/front_probes.hpp"
#include "perifrac/app/simulation.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

// A tube 4 dx wide (rigid walls 3 dx thick), 20 dx of water, inflow at the top 4 rows
// pushing down at 1 m/s; the bottom is open, so the water runs out freely.
std::string tube_case(double angle_deg, long steps) {
  return R"(dimension: 2
discretization: {spacing: 0.01, lattice_angle: )" + std::to_string(angle_deg) + R"(}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - {name: left, material: m, rigid: true, region: {box: {min: [-0.03, -0.1], max: [0, 0.2]}}}
  - {name: right, material: m, rigid: true, region: {box: {min: [0.04, -0.1], max: [0.07, 0.2]}}}
fluids:
  - name: water
    region: {box: {min: [0, 0], max: [0.04, 0.2]}}
    rho0: 1000
    sound_speed: 30
    C_l: 0.3
    surface_density_floor: true
    density_diffusion: 0.1
    inflow: {region: {box: {min: [0, 0.16], max: [0.04, 0.25]}}, velocity: [0, -1]}
time: {dt: 5e-5, steps: )" + std::to_string(steps) + "}\n";
}

TEST(FluidInflow, CreatesPointsAtTheInjectedRate) {
  const CaseSpec spec = read_case_text(tube_case(0, 1000), "tube.yaml");
  Simulation<2> sim(spec);
  sim.initialise();
  const auto& fp = sim.fluid()->points();
  const std::size_t n0 = fp.size();
  ASSERT_EQ(n0, 80u);
  const auto& inlet = sim.fluid()->inflow().inlets().at(0);
  EXPECT_EQ(inlet.slab.size(), 4u);
  EXPECT_NEAR(inlet.period, 0.01, 1e-12);
  const double dx = 0.01, width = 0.04, v = 1.0, cell = dx * dx;
  for (long s = 0; s < sim.total_steps(); ++s) {
    sim.step();
    const double t = sim.time();
    const double created = static_cast<double>(fp.size() - n0) * cell;
    // Within one row of points of v W t, and never ahead of it.
    ASSERT_LE(created, v * width * t + 1e-12) << "step " << s;
    ASSERT_GT(created, v * width * t - width * dx - 1e-12) << "step " << s;
  }
  EXPECT_EQ(fp.size() - n0, 4u * 5u);  // 0.05 m of travel = 5 rows of 4
  std::vector<double> row;
  sim.fluid()->inflow_values(row);
  ASSERT_EQ(row.size(), 5u);
  EXPECT_NEAR(row[0], v * width * sim.time(), 1e-12);  // injected volume
  EXPECT_NEAR(row[1], v * width, 1e-12);               // rate
  EXPECT_EQ(row[2], 20.0);
  std::set<std::int64_t> ids(fp.global_id.begin(), fp.global_id.end());
  EXPECT_EQ(ids.size(), fp.size());
  EXPECT_GE(*ids.begin(), static_cast<std::int64_t>(sim.real_points()));
}

// A volume-rate source (inflow `rate`): the piston runs at Q / A along the velocity's
// direction (its magnitude, 3 m/s here, is not used), so the series report Q t and Q, and
// the points created lag Q t by less than one slab (A P: they come a whole slab at a time).
TEST(FluidInflow, RateSetsThePistonSpeedAndTheInjectedVolume) {
  std::string text = tube_case(0, 1000);
  const std::string piston = "velocity: [0, -1]}";
  text.replace(text.find(piston), piston.size(), "velocity: [0, -3], rate: 0.02}");
  const CaseSpec spec = read_case_text(text, "tube.yaml");
  ASSERT_TRUE(spec.fluids.at(0).inflow->rate.has_value());
  Simulation<2> sim(spec);
  sim.initialise();
  const auto& fp = sim.fluid()->points();
  const std::size_t n0 = fp.size();
  const auto& inlet = sim.fluid()->inflow().inlets().at(0);
  const double q = 0.02, area = 0.04, cell = 0.01 * 0.01, slab_volume = area * 0.01;
  ASSERT_NEAR(inlet.area, area, 1e-12);
  EXPECT_NEAR(inlet.speed, q / area, 1e-12);  // 0.5 m/s
  EXPECT_NEAR(inlet.velocity[1], -q / area, 1e-12);
  for (long s = 0; s < sim.total_steps(); ++s) {
    sim.step();
    const double injected = q * sim.time();
    const double created = static_cast<double>(fp.size() - n0) * cell;
    ASSERT_LE(created, injected + 1e-12) << "step " << s;
    ASSERT_GT(created, injected - slab_volume - 1e-12) << "step " << s;
  }
  EXPECT_NEAR(sim.time(), 0.05, 1e-12);
  EXPECT_EQ(fp.size() - n0, 4u * 2u);  // Q t = 1e-3 m^3 = 2.5 slabs of 4e-4: two created
  std::vector<double> row;
  sim.fluid()->inflow_values(row);
  ASSERT_EQ(row.size(), 5u);
  EXPECT_NEAR(row[0], q * sim.time(), 1e-12);  // NAME_inflow_volume
  EXPECT_NEAR(row[1], q, 1e-12);               // NAME_inflow_rate
}

// The same in 3D: a square tube 4 dx x 4 dx along z (four rigid walls), Q = 1.6e-3 m^3/s
// through A = 1.6e-3 m^2, so 1 m/s; 500 steps of 5e-5 s inject 4e-5 m^3 = 2.5 slabs.
TEST(FluidInflow, RateIn3D) {
  const std::string wall = "material: m, rigid: true, region: {box: {min: ";
  const std::string text = R"(dimension: 3
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - {name: west, )" + wall + R"([-0.03, -0.03, -0.05], max: [0, 0.07, 0.15]}}}
  - {name: east, )" + wall + R"([0.04, -0.03, -0.05], max: [0.07, 0.07, 0.15]}}}
  - {name: south, )" + wall + R"([0, -0.03, -0.05], max: [0.04, 0, 0.15]}}}
  - {name: north, )" + wall + R"([0, 0.04, -0.05], max: [0.04, 0.07, 0.15]}}}
fluids:
  - name: water
    region: {box: {min: [0, 0, 0], max: [0.04, 0.04, 0.12]}}
    rho0: 1000
    sound_speed: 30
    C_l: 0.3
    inflow: {region: {box: {min: [0, 0, 0.08], max: [0.04, 0.04, 0.2]}}, velocity: [0, 0, -1], rate: 1.6e-3}
time: {dt: 5e-5, steps: 500}
)";
  const CaseSpec spec = read_case_text(text, "tube3d.yaml");
  Simulation<3> sim(spec);
  sim.initialise();
  const auto& fp = sim.fluid()->points();
  const std::size_t n0 = fp.size();
  const auto& inlet = sim.fluid()->inflow().inlets().at(0);
  const double q = 1.6e-3, area = 0.04 * 0.04, cell = 1e-6;
  ASSERT_EQ(inlet.slab.size(), 16u);
  ASSERT_NEAR(inlet.area, area, 1e-12);
  EXPECT_NEAR(inlet.speed, 1.0, 1e-12);
  for (long s = 0; s < sim.total_steps(); ++s) sim.step();
  const double injected = q * sim.time(), created = static_cast<double>(fp.size() - n0) * cell;
  EXPECT_LE(created, injected + 1e-12);
  EXPECT_GT(created, injected - area * 0.01 - 1e-12);  // less than one slab behind
  EXPECT_EQ(fp.size() - n0, 16u * 2u);
  std::vector<double> row;
  sim.fluid()->inflow_values(row);
  EXPECT_NEAR(row[0], injected, 1e-12);
  EXPECT_NEAR(row[1], q, 1e-12);
}

TEST(FluidInflow, PrescribedPointsMoveAtTheInflowVelocity) {
  const CaseSpec spec = read_case_text(tube_case(0, 400), "tube.yaml");
  Simulation<2> sim(spec);
  sim.initialise();
  const auto& fp = sim.fluid()->points();
  long released = 0;
  for (long s = 0; s < sim.total_steps(); ++s) {
    std::vector<Vec<2>> before(fp.position.begin(), fp.position.end());
    std::vector<std::uint8_t> flags(fp.flags.begin(), fp.flags.end());
    sim.step();
    for (std::size_t i = 0; i < before.size(); ++i) {
      if (!(flags[i] & kFluidPrescribed)) continue;
      // A point prescribed over the step moved by exactly v dt, whatever the fluid force.
      ASSERT_NEAR(fp.position[i][0], before[i][0], 1e-15) << i;
      ASSERT_NEAR(fp.position[i][1], before[i][1] - 1.0 * sim.dt(), 1e-15) << i;
      const bool inside = fp.position[i][1] >= 0.16;
      ASSERT_EQ(static_cast<bool>(fp.flags[i] & kFluidPrescribed), inside) << i;
      if (inside) {
        ASSERT_DOUBLE_EQ(fp.velocity[i][1], -1.0);
        ASSERT_DOUBLE_EQ(fp.velocity[i][0], 0.0);
      } else {
        ++released;
      }
    }
  }
  EXPECT_EQ(released, 8);  // 0.02 m of travel: two rows of 4 left the buffer
  // The free water below is pushed down the tube: its momentum points down.
  double py = 0;
  for (std::size_t i = 0; i < fp.size(); ++i)
    if (!(fp.flags[i] & kFluidPrescribed)) py += fp.mass[i] * fp.velocity[i][1];
  EXPECT_LT(py, 0.0);
}

// A drained in-situ phase (in_situ.fluid: drained): through its 50 steps every point keeps
// its initial density and the piston waits (nothing injected, its points where they began);
// from step 51 the piston runs, so after 150 steps it has travelled 100 steps' worth. Sealed
// (the default), it runs from the first step.
TEST(FluidInflow, ADrainedInSituPhaseHoldsTheFluidAndThePiston) {
  for (const bool drained : {true, false}) {
    SCOPED_TRACE(drained);
    std::string text = tube_case(0, 150);
    text += drained ? "in_situ: {steps: 50, fluid: drained}\n" : "in_situ: {steps: 50}\n";
    Simulation<2> sim(read_case_text(text, "tube.yaml"));
    sim.initialise();
    const auto& fp = sim.fluid()->points();
    const std::vector<double> rho0 = fp.density;
    const std::vector<Vec<2>> y0 = fp.position;
    std::vector<double> row;
    for (long s = 1; s <= 50; ++s) sim.step();
    sim.fluid()->inflow_values(row);
    if (drained) {
      EXPECT_EQ(row[0], 0.0);  // injected volume
      ASSERT_EQ(fp.size(), rho0.size());
      for (std::size_t i = 0; i < fp.size(); ++i) {
        ASSERT_EQ(fp.density[i], rho0[i]) << "point " << i;
        if (fp.flags[i] & kFluidPrescribed) {
          ASSERT_EQ(fp.position[i], y0[i]) << "point " << i;
        }
      }
    } else {
      EXPECT_NEAR(row[0], 0.04 * 1.0 * 50 * 5e-5, 1e-12);
    }
    for (long s = 51; s <= 150; ++s) sim.step();
    row.clear();
    sim.fluid()->inflow_values(row);
    EXPECT_NEAR(row[0], 0.04 * 1.0 * (drained ? 100 : 150) * 5e-5, 1e-12);
  }
}

TEST(FluidInflow, RotatedLatticeRepeatsByItsPeriod) {
  const CaseSpec spec = read_case_text(tube_case(45, 400), "tube.yaml");
  Simulation<2> sim(spec);
  sim.initialise();
  const auto& inlet = sim.fluid()->inflow().inlets().at(0);
  EXPECT_NEAR(inlet.period, 0.01 * std::sqrt(2.0), 1e-12);
  const std::size_t n0 = sim.fluid()->points().size();
  for (long s = 0; s < sim.total_steps(); ++s) sim.step();
  // 0.02 m of travel, one slab per sqrt(2) dx: one slab.
  EXPECT_EQ(sim.fluid()->points().size() - n0, inlet.slab.size());
  EXPECT_NEAR(inlet.area, 0.04, 0.01);  // about the tube's width (lattice-dependent)
}

// tests/bad_input_setup: cases the reader accepts but the run rejects when it fills the
// lattice (the inflow needs the fluid's points; the crack flow, the bodies' spacings):
// InputError at the line and key of the
// first line's "# expect: LINE KEY" (the command maps it to exit code 2).
TEST(FluidInflow, SetupErrorsNameTheInflow) {
  namespace fs = std::filesystem;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(PERIFRAC_SOURCE_DIR) / "tests/bad_input_setup")) {
    std::ifstream in(entry.path());
    std::string first, tag, key;
    int line = 0;
    std::getline(in, first);
    std::istringstream(first) >> tag >> tag >> line >> key;
    const CaseSpec spec = read_case(entry.path().string());
    try {
      Simulation<2> sim(spec);
      ADD_FAILURE() << entry.path() << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
    }
    ++files;
  }
  EXPECT_EQ(files, 6);
}

TEST(DamageFront, FurthestDamagedPointAlongTheDirection) {
  PointStore<2> p;
  p.resize(4);
  for (int i = 0; i < 4; ++i) p.reference[i] = Vec<2>(0.1, 0.15 - 0.01 * i);
  p.damage = {0.5, 0.39, 0.4, 0.1};
  const Vec<2> down(0, -1);
  EXPECT_NEAR(probe_damage_front(p, 4, Vec<2>(0.1, 0.15), down, 0.4), 0.02, 1e-12);
  EXPECT_NEAR(probe_damage_front(p, 2, Vec<2>(0.1, 0.15), down, 0.4), 0.0, 1e-12);
  EXPECT_EQ(probe_damage_front(p, 4, Vec<2>(0.1, 0.15), down, 0.6), 0.0);
}

}  // namespace
}  // namespace perifrac
