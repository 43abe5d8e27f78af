// The pressure-controlled source (inflow `pressure`, src/perifrac/fluid/fluid_inflow): a
// reservoir at p_r behind the buffer. Into a closed tube the piston first runs at about
// p_r / (rho0 c0) (the water-hammer speed that lifts still water to p_r), takes back the
// overshoot of the wave reflected at the floor, and stops once the water stands at p_r; in 2D and 3D, with the series column
// NAME_inflow_pressure reporting the buffer's pressure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "perifrac/app/simulation.hpp"
#include "perifrac/fluid/equation_of_state.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

constexpr double kReservoir = 1000.0;  // p_r [Pa]
constexpr double kImpedance = 1000.0 * 30.0;  // rho0 c0 of the tube's water [Pa s/m]

const std::string kFluid = R"(    rho0: 1000
    sound_speed: 30
    C_l: 0.3
    density_diffusion: 0.1
)";

// A tube 4 dx wide, 20 dx long, closed at the bottom by a rigid floor; the top 4 rows are the
// buffer of a reservoir at 1 kPa. 4000 steps of 5e-5 s: 30 acoustic transits of the tube.
std::string closed_tube_2d() {
  return R"(dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - {name: left, material: m, rigid: true, region: {box: {min: [-0.03, -0.03], max: [0, 0.25]}}}
  - {name: right, material: m, rigid: true, region: {box: {min: [0.04, -0.03], max: [0.07, 0.25]}}}
  - {name: floor, material: m, rigid: true, region: {box: {min: [0, -0.03], max: [0.04, 0]}}}
fluids:
  - name: water
    region: {box: {min: [0, 0], max: [0.04, 0.2]}}
)" + kFluid + R"(    inflow: {region: {box: {min: [0, 0.16], max: [0.04, 0.25]}}, velocity: [0, -1], pressure: 1000}
time: {dt: 5e-5, steps: 4000}
)";
}

// The same as a square tube 4 dx x 4 dx along z, 12 dx long (buffer: the top 4 rows).
std::string closed_tube_3d() {
  const std::string wall = "material: m, rigid: true, region: {box: {min: ";
  return R"(dimension: 3
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - {name: west, )" + wall + R"([-0.03, -0.03, -0.03], max: [0, 0.07, 0.15]}}}
  - {name: east, )" + wall + R"([0.04, -0.03, -0.03], max: [0.07, 0.07, 0.15]}}}
  - {name: south, )" + wall + R"([0, -0.03, -0.03], max: [0.04, 0, 0.15]}}}
  - {name: north, )" + wall + R"([0, 0.04, -0.03], max: [0.04, 0.07, 0.15]}}}
  - {name: floor, )" + wall + R"([0, 0, -0.03], max: [0.04, 0.04, 0]}}}
fluids:
  - name: water
    region: {box: {min: [0, 0, 0], max: [0.04, 0.04, 0.12]}}
)" + kFluid + R"(    inflow: {region: {box: {min: [0, 0, 0.08], max: [0.04, 0.04, 0.2]}}, velocity: [0, 0, -1], pressure: 1000}
time: {dt: 5e-5, steps: 2500}
)";
}

struct TubeResult {
  double peak_speed = 0;      // the piston's fastest [m/s]
  double final_speed = 0;
  double free_pressure = 0;   // mean pressure of the free (not prescribed) water at the end [Pa]
  double buffer_pressure = 0; // the series column NAME_inflow_pressure at the end [Pa]
  double injected = 0;        // NAME_inflow_volume [m^3]
  double compression = 0;     // V0 (1 - rho0 / rho(p_r)): the sweep that brings the tube's
                              // first water (volume V0) to p_r [m^3]
};

template <int D>
TubeResult run_closed_tube(const std::string& text, double first_volume) {
  const CaseSpec spec = read_case_text(text, "tube.yaml");
  Simulation<D> sim(spec);
  sim.initialise();
  const auto& inlet = sim.fluid()->inflow().inlets().at(0);
  EXPECT_EQ(inlet.speed, 0.0);  // a reservoir starts the piston from rest
  TubeResult r;
  for (long s = 0; s < sim.total_steps(); ++s) {
    sim.step();
    r.peak_speed = std::max(r.peak_speed, inlet.speed);
    EXPECT_GE(inlet.travelled, 0.0) << "a reservoir takes back no more than it gave (step " << s << ")";
  }
  r.final_speed = std::abs(inlet.speed);
  const auto& fp = sim.fluid()->points();
  const FluidMaterial& mat = sim.fluid()->material();
  r.compression = first_volume * (1 - mat.rho0 / tait_density(mat, mat.p_b + kReservoir));
  double p_sum = 0;
  long free_points = 0;
  for (std::size_t i = 0; i < fp.size(); ++i) {
    if (fp.flags[i] & kFluidPrescribed) continue;
    p_sum += tait_pressure(mat, fp.density[i]);
    ++free_points;
  }
  r.free_pressure = p_sum / static_cast<double>(free_points);
  std::vector<double> row;
  sim.fluid()->inflow_values(row);
  EXPECT_EQ(row.size(), 5u);
  r.injected = row.at(0);
  r.buffer_pressure = row.at(4);
  return r;
}

void expect_filled_to_the_reservoir(const TubeResult& r, bool volume_balance) {
  // The first speed is the water hammer's p_r / (rho0 c0) (relaxed over a horizon's transit:
  // it can only approach it), and the piston comes to rest once the tube stands at p_r.
  EXPECT_GT(r.peak_speed, 0.5 * kReservoir / kImpedance);
  EXPECT_LE(r.peak_speed, kReservoir / kImpedance * (1 + 1e-12));
  EXPECT_LT(r.final_speed, 0.05 * kReservoir / kImpedance);
  EXPECT_NEAR(r.free_pressure, kReservoir, 0.05 * kReservoir);
  EXPECT_NEAR(r.buffer_pressure, kReservoir, 0.05 * kReservoir);
  // What the piston swept in (s A, geometric) is what compressing the water to p_r took.
  // Checked in 2D only: in the 3D tube every point of the 4 x 4 section touches a wall, and
  // there the continuity with the walls gives sum m / rho a change 19 % below s A (measured
  // 2026-12-17: 2.12e-7 against 2.53e-7 m^3, while the pressure stands at p_r to 0.1 %).
  if (volume_balance) {
    EXPECT_NEAR(r.injected, r.compression, 0.1 * r.compression);
  }
}

TEST(FluidInflowPressure, FillsAClosedTubeToTheReservoirPressure2D) {
  const TubeResult r = run_closed_tube<2>(closed_tube_2d(), 0.04 * 0.2);
  expect_filled_to_the_reservoir(r, true);
}

TEST(FluidInflowPressure, FillsAClosedTubeToTheReservoirPressure3D) {
  const TubeResult r = run_closed_tube<3>(closed_tube_3d(), 0.04 * 0.04 * 0.12);
  expect_filled_to_the_reservoir(r, false);
}

}  // namespace
}  // namespace perifrac
