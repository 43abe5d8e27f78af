// The energy guard (issue 20, part 4; Simulation::check_energy_growth): a run at three times
// the stable step stops with a NumericalError on the solid's kinetic energy, before any point
// has moved a spacing in one step; at the default step the same case runs through.
#include <gtest/gtest.h>

#include <string>

#include "perifrac/app/simulation.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

// A plate pulled at its ends (plate_tension's loading, smaller).
const char* kPulledPlate = R"(dimension: 2
discretization: {spacing: 0.001}
materials: {m: {density: 1180, youngs_modulus: 3.2e9, poisson_ratio: 0.3}}
bodies: [{name: plate, material: m, region: {box: {min: [0, 0], max: [0.04, 0.02]}}}]
boundary_conditions:
  - {region: {box: {min: [0, 0], max: [0.003, 0.02]}}, velocity: {x: -1}}
  - {region: {box: {min: [0.037, 0], max: [0.04, 0.02]}}, velocity: {x: 1}}
time: {steps: 200}
)";

TEST(EnergyGuard, ThreeTimesTheStableStepStopsOnTheKineticEnergy) {
  const CaseSpec probe = read_case_text(kPulledPlate, "plate.yaml");
  const double stable = Simulation<2>(probe).stable_dt();
  const CaseSpec spec = read_case_text(kPulledPlate, "plate.yaml", {"time.dt=" + std::to_string(3 * stable)});
  Simulation<2> sim(spec);
  sim.initialise();
  try {
    for (long s = 0; s < sim.total_steps(); ++s) sim.step();
    FAIL() << "no NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("kinetic energy"), std::string::npos) << e.what();
    EXPECT_LT(e.step(), 50);
  }
}

TEST(EnergyGuard, TheDefaultStepRunsThrough) {
  Simulation<2> sim(read_case_text(kPulledPlate, "plate.yaml"));
  sim.initialise();
  for (long s = 0; s < sim.total_steps(); ++s) sim.step();
  EXPECT_GT(sim.energies().kinetic, 0.0);
}

}  // namespace
}  // namespace perifrac
