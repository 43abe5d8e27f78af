// The in-situ phase (`in_situ`, spec/in_situ_spec.hpp): no bond breaks during it; with
// fracture_reference: in_situ the criterion then counts from each bond's tensile stretch at
// its end, with `undeformed` from the unstressed lattice; the crack-flow inlet waits for it;
// its errors name file, line and key (exit 2). The restart across its end is in
// test_restart.cpp (restart_support.hpp, solid_in_situ).
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace perifrac {
namespace {

using namespace cli;  // the helpers of cli_support.hpp

// A bar (s_c = 1e-3) pulled at both ends at 0.05 m/s: its strain grows by about 2.2e-3 over
// the first 1000 steps, 4.4e-4 over the next 200 and 5.5e-3 over the next 2500 (dt 5.3e-7 s).
std::string pulled_bar(const std::string& in_situ, long steps) {
  return R"(dimension: 2
discretization: {spacing: 0.001}
materials:
  m: {density: 1000, youngs_modulus: 1e9, poisson_ratio: 0.25, critical_stretch: 0.001}
bodies:
  - {name: bar, material: m, region: {box: {min: [0, 0], max: [0.03, 0.008]}}}
boundary_conditions:
  - {name: left, region: {box: {min: [0, 0], max: [0.003, 0.008]}}, velocity: {x: -0.05}}
  - {name: right, region: {box: {min: [0.027, 0], max: [0.03, 0.008]}}, velocity: {x: 0.05}}
)" + in_situ + "time: {steps: " + std::to_string(steps) + "}\noutput: {frame_every: 0, series_every: 100}\n";
}

// `perifrac run` of `yaml` (written to dir/case.yaml) into dir/out.
Result run_case(const TempDir& dir, const std::string& yaml) {
  write(dir / "case.yaml", yaml);
  return perifrac({"run", (dir / "case.yaml").string(), "-o", (dir / "out").string()}, dir);
}

long broken_after(const std::string& yaml) {
  TempDir dir;
  const Result r = run_case(dir, yaml);
  EXPECT_EQ(r.code, 0) << r.err;
  return read_json(dir / "out" / "summary.json").value("broken_bonds", -1L);
}

const std::string kPhase = "in_situ: {steps: 1000, damping: 20000}\n";
const std::string kUndeformed = "in_situ: {steps: 1000, damping: 20000, fracture_reference: undeformed}\n";

TEST(InSitu, WithoutAPhaseTheStretchedBarBreaks) {
  EXPECT_GT(broken_after(pulled_bar("", 1200)), 0);
}

TEST(InSitu, NoBondBreaksDuringThePhase) {
  // The phase lasts the run (which warns), the strain past 2 s_c.
  TempDir dir;
  const Result r = run_case(dir, pulled_bar(kUndeformed, 1000));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "warning: the in-situ phase (1000 steps) lasts the whole run")) << r.err;
  EXPECT_EQ(read_json(dir / "out" / "summary.json").value("broken_bonds", -1L), 0);
}

TEST(InSitu, TheCriterionCountsFromTheInSituStretch) {
  // 2.6e-3 in all, but only 4.4e-4 past the state at the phase's end: intact.
  EXPECT_EQ(broken_after(pulled_bar(kPhase, 1200)), 0);
  // 5.5e-3 past it: the bar breaks.
  EXPECT_GT(broken_after(pulled_bar(kPhase, 3700)), 0);
}

TEST(InSitu, TheUndeformedReferenceBreaksAtTheEndOfThePhase) {
  EXPECT_GT(broken_after(pulled_bar(kUndeformed, 1200)), 0);
}

TEST(InSitu, ACompressedBondStillBreaksAtSc) {
  // The bar starts compressed by 3e-3 and is pulled: at the phase's end it is still at
  // about -0.8e-3, at the end at about +0.6e-3. Its in-situ tension is 0, so it must reach
  // s_c = 1e-3 from its undeformed length: intact (counted from -0.8e-3 it would break).
  std::string bar = pulled_bar(kPhase, 1640);
  const std::string body = "region: {box: {min: [0, 0], max: [0.03, 0.008]}}";
  bar.replace(bar.find(body), body.size(), body + ", initial_displacement_gradient: [[-3e-3, 0], [0, 0]], "
                                                  "initial_displacement_origin: [0.015, 0]");
  EXPECT_EQ(broken_after(bar), 0);
  // The same bar pulled further, to about +1.7e-3: it breaks.
  std::string further = bar;
  further.replace(further.find("steps: 1640"), 11, "steps: 2150");
  EXPECT_GT(broken_after(further), 0);
}

TEST(InSitu, CheckAndSummaryReportThePhase) {
  TempDir dir;
  const Result r = run_case(dir, pulled_bar(kPhase, 1200));
  ASSERT_EQ(r.code, 0) << r.err;
  const Result c = perifrac({"check", (dir / "case.yaml").string()}, dir);
  EXPECT_EQ(c.code, 0) << c.err;
  EXPECT_TRUE(contains(c.out, "in situ: steps 0-1000")) << c.out;
  EXPECT_TRUE(contains(r.err, "in situ: steps 0-1000")) << r.err;
  const nlohmann::json s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s["in_situ"].value("steps", 0L), 1000);
  EXPECT_DOUBLE_EQ(s["in_situ"].value("damping", 0.0), 20000.0);
  EXPECT_EQ(s["in_situ"].value("fracture_reference", ""), "in_situ");
  EXPECT_EQ(s["in_situ"].value("fluid", ""), "sealed");
  EXPECT_TRUE(contains(slurp(dir / "out" / "case.resolved.yaml"), "fracture_reference: in_situ"));
}

TEST(InSitu, TheCrackInletWaitsForThePhase) {
  // Water fed into a cut: nothing is injected before the phase ends, then at the rate.
  const std::string yaml = R"(dimension: 2
discretization: {spacing: 0.002}
materials:
  m: {density: 1180, youngs_modulus: 2.8e9, poisson_ratio: 0.37, fracture_toughness: 1.88e6}
bodies:
  - {name: block, material: m, region: {box: {min: [0, 0], max: [0.06, 0.05]}}}
precracks:
  - segment: [[0.03, 0.04], [0.03, 0.06]]
fluids:
  - {name: water, rho0: 1000, sound_speed: 1500, viscosity: 0.001}
coupling: {crack_flow: lubrication, crack_inlet: [0.03, 0.05], crack_injection_rate: 1e-4}
in_situ: {steps: 50}
time: {steps: 80, dt: 5e-7}
output: {frame_every: 0, series_every: 10}
)";
  TempDir dir;
  const Result r = run_case(dir, yaml);
  ASSERT_EQ(r.code, 0) << r.err;
  // crack_injected_volume by row (every 10 steps): 0 up to step 50, then 10 x 5e-7 x 1e-4
  // more per row.
  std::istringstream series(slurp(dir / "out" / "series.csv"));
  std::string line;
  std::getline(series, line);
  std::vector<std::string> names;
  for (std::istringstream head(line); std::getline(head, line, ',');) names.push_back(line);
  const auto column = std::find(names.begin(), names.end(), "crack_injected_volume") - names.begin();
  ASSERT_LT(column, static_cast<long>(names.size()));
  int rows = 0;
  while (std::getline(series, line)) {
    std::vector<double> row;
    for (std::istringstream cells(line); std::getline(cells, line, ',');) row.push_back(std::stod(line));
    const double step = row[0], injected = row[static_cast<std::size_t>(column)];
    EXPECT_NEAR(injected, std::max(0.0, step - 50) * 5e-7 * 1e-4, 1e-15) << "step " << step;
    ++rows;
  }
  EXPECT_EQ(rows, 9);
}

TEST(InSitu, BadInputNamesTheKey) {
  const auto refused = [](const std::string& in_situ, long steps, const std::string& message) {
    TempDir dir;
    write(dir / "case.yaml", pulled_bar(in_situ, steps));
    const Result r = perifrac({"check", (dir / "case.yaml").string()}, dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "case.yaml:")) << r.err;
    EXPECT_TRUE(contains(r.err, message)) << r.err;
  };
  refused("in_situ: {steps: 100, fracture_reference: sideways}\n", 200, "unknown fracture reference 'sideways'");
  refused("in_situ: {steps: 0}\n", 200, "in_situ.steps");
  refused("in_situ: {damping: 5}\n", 200, "steps");
  refused("in_situ: {steps: 10, damping: -1}\n", 200, "in_situ.damping");
}

}  // namespace
}  // namespace perifrac
