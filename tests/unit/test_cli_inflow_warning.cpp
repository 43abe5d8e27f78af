// The piston inflow moves at its velocity whatever resists it, so `check` and `run` warn,
// naming the body and the inflow's fluid, when a deformable body has no fixed or velocity
// condition to hold it (app/unheld_bodies.hpp); a held body draws no warning. `check`
// shows a volume-rate source's derived speed.
#include <gtest/gtest.h>

#include <string>

#include "cli_support.hpp"

namespace perifrac {
namespace {

using namespace cli;  // the helpers of cli_support.hpp

// Water pushed down a rigid tube by an inflow onto an elastic plate below the tube's open
// end; the plate is loaded by a face pressure on its bottom, plus `hold` (a boundary
// condition entry, or nothing).
std::string plate_under_tube(const std::string& hold) {
  return R"(dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - {name: left, material: m, rigid: true, region: {box: {min: [-0.03, -0.1], max: [0, 0.2]}}}
  - {name: right, material: m, rigid: true, region: {box: {min: [0.04, -0.1], max: [0.07, 0.2]}}}
  - {name: plate, material: m, region: {box: {min: [-0.05, -0.2], max: [0.09, -0.15]}}}
fluids:
  - name: water
    region: {box: {min: [0, 0], max: [0.04, 0.2]}}
    rho0: 1000
    sound_speed: 30
    inflow: {region: {box: {min: [0, 0.16], max: [0.04, 0.25]}}, velocity: [0, -1]}
boundary_conditions:
  - name: back_pressure
    pressure: {value: 1e3, face: [[-0.05, -0.2], [0.09, -0.2]], normal: [0, 1]}
)" + hold + "time: {dt: 5e-5, steps: 2}\n";
}

TEST(InflowWarning, NamesAnUnheldBodyAndTheInflow) {
  TempDir dir;
  write(dir / "case.yaml", plate_under_tube(""));
  for (const char* command : {"check", "run"}) {
    std::vector<std::string> args = {command, (dir / "case.yaml").string()};
    if (std::string(command) == "run") args.insert(args.end(), {"-o", (dir / "out").string()});
    const Result r = perifrac(args, dir);
    ASSERT_EQ(r.code, 0) << command << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "perifrac: warning: body 'plate' has no fixed or velocity boundary "
                                "condition, but the inflow of fluid 'water'"))
        << command << ": " << r.err;
    // The rigid tube walls need no holding.
    EXPECT_FALSE(contains(r.err, "body 'left'")) << command << ": " << r.err;
    EXPECT_FALSE(contains(r.err, "body 'right'")) << command << ": " << r.err;
  }
}

TEST(InflowWarning, SilentWhenTheBodyIsHeld) {
  TempDir dir;
  // One fixed component on one edge is enough: the piston can no longer carry the plate away.
  write(dir / "fixed.yaml",
        plate_under_tube("  - {name: base, body: plate, region: {box: {min: [-0.05, -0.2], max: "
                         "[0.09, -0.19]}}, fixed: [y]}\n"));
  write(dir / "pulled.yaml",
        plate_under_tube("  - {name: base, body: plate, region: {box: {min: [-0.05, -0.2], max: "
                         "[0.09, -0.19]}}, velocity: {x: 0.1}}\n"));
  for (const char* name : {"fixed.yaml", "pulled.yaml"}) {
    const Result r = perifrac({"check", (dir / name).string()}, dir);
    ASSERT_EQ(r.code, 0) << name << ": " << r.err;
    EXPECT_FALSE(contains(r.err, "has no fixed or velocity boundary condition")) << name << ": " << r.err;
  }
}

// `check` shows the speed a volume-rate source derives from Q and the buffer's cross-section.
TEST(InflowCheck, PrintsTheRateSourcesSpeed) {
  TempDir dir;
  std::string text = plate_under_tube("");
  const std::string piston = "velocity: [0, -1]}";
  text.replace(text.find(piston), piston.size(), "velocity: [0, -1], rate: 0.02}");
  write(dir / "case.yaml", text);
  const Result r = perifrac({"check", (dir / "case.yaml").string()}, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  // A = 4 points x dx^2 / dx = 0.04 m^2 (thickness 1), so 0.5 m/s.
  EXPECT_TRUE(contains(r.out, "inflow of fluid water: cross-section 0.04 m^2, speed 0.5 m/s, rate 0.02 m^3/s"))
      << r.out;
}

}  // namespace
}  // namespace perifrac
