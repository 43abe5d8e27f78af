// The quasi-static keys of the case file: time.solver with its tolerance and iteration
// limit, face pressures and apertures (defaults, values, the resolved-case round trip).
// Malformed uses are in tests/bad_input (static_*, pressure_*, aperture_*).
#include <gtest/gtest.h>

#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

const char* kStaticCase = R"(dimension: 2
thickness: 0.5
discretization: {spacing: 0.1}
materials:
  rock: {density: 2500, youngs_modulus: 10e9, poisson_ratio: 0.2}
bodies:
  - {name: plate, material: rock, region: {box: {min: [0, 0], max: [2, 2]}}}
boundary_conditions:
  - name: face
    pressure: {value: 17.5e6, face: [[0, 0], [1, 0]], normal: [0, 3]}
    body: plate
apertures:
  - {face: [[0, 0], [1, 0]], normal: [0, 1]}
  - {name: other, face: [[0, 1], [1, 1]], normal: [0, -1], symmetric: false, samples: 20}
time: {solver: static, tolerance: 1e-7, max_iterations: 1e4}
)";

TEST(CaseReaderStatic, ReadsTheStaticKeys) {
  const CaseSpec s = read_case_text(kStaticCase, "static.yaml");
  EXPECT_EQ(s.time.solver, SolverKind::static_relaxation);
  EXPECT_DOUBLE_EQ(s.time.tolerance, 1e-7);
  EXPECT_EQ(s.time.max_iterations, 10000);
  EXPECT_FALSE(s.time.steps.has_value());
  EXPECT_FALSE(s.time.end_time.has_value());
  ASSERT_EQ(s.boundaries.size(), 1u);
  const BoundarySpec& bc = s.boundaries[0];
  ASSERT_TRUE(bc.pressure.has_value());
  EXPECT_DOUBLE_EQ(*bc.pressure, 17.5e6);
  EXPECT_EQ(bc.region, nullptr);
  EXPECT_EQ(bc.face_b, Vec3(1, 0, 0));
  EXPECT_EQ(bc.face_normal, Vec3(0, 3, 0));  // kept as given; normalised where used
  ASSERT_EQ(s.apertures.size(), 2u);
  EXPECT_EQ(s.apertures[0].name, "aperture0");
  EXPECT_TRUE(s.apertures[0].symmetric);
  EXPECT_EQ(s.apertures[0].samples, 9);
  EXPECT_EQ(s.apertures[1].name, "other");
  EXPECT_FALSE(s.apertures[1].symmetric);
  EXPECT_EQ(s.apertures[1].samples, 20);
}

TEST(CaseReaderStatic, DynamicIsTheDefaultSolver) {
  std::string text = kStaticCase;
  text.replace(text.find("time:"), std::string::npos, "time: {steps: 10}\n");
  const CaseSpec s = read_case_text(text, "dynamic.yaml");
  EXPECT_EQ(s.time.solver, SolverKind::dynamic);
  EXPECT_EQ(*s.time.steps, 10);
}

TEST(CaseReaderStatic, ResolvedCaseRoundTrips) {
  const CaseSpec first = read_case_text(kStaticCase, "static.yaml");
  const std::string resolved = resolved_case_yaml(first);
  SCOPED_TRACE(resolved);
  const CaseSpec second = read_case_text(resolved, "static.yaml");  // same name: same Source line
  EXPECT_EQ(resolved_case_yaml(second), resolved);
  EXPECT_EQ(second.time.solver, SolverKind::static_relaxation);
  EXPECT_DOUBLE_EQ(second.time.tolerance, 1e-7);
  ASSERT_TRUE(second.boundaries[0].pressure.has_value());
  EXPECT_EQ(second.boundaries[0].body, "plate");
  EXPECT_EQ(second.apertures.size(), 2u);
}

TEST(CaseReaderStatic, OverridesSwitchTheSolver) {
  std::string text = kStaticCase;
  text.replace(text.find("time:"), std::string::npos, "time: {steps: 10}\n");
  // Switching to static with steps still in the file is an error (at the steps key);
  // replacing the whole time map works.
  EXPECT_THROW(read_case_text(text, "dynamic.yaml", {"time.solver=static"}), InputError);
  const CaseSpec s = read_case_text(text, "dynamic.yaml", {"time={solver: static}"});
  EXPECT_EQ(s.time.solver, SolverKind::static_relaxation);
  EXPECT_DOUBLE_EQ(s.time.tolerance, 1e-6);
  EXPECT_EQ(s.time.max_iterations, 100000);
}

}  // namespace
}  // namespace perifrac
