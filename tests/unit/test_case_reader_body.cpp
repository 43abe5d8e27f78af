// The case reader: a body's pre-strain (initial_displacement_gradient and origin).
#include <gtest/gtest.h>

#include <tuple>

#include "case_reader_support.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

using namespace case_test;

// kMinimal's body with extra keys (one YAML flow-map fragment each).
std::string body_case(const std::string& extra, int dimension = 2) {
  return dimension == 2
             ? "dimension: 2\ndiscretization: {spacing: 0.5}\n"
               "materials: {m: {density: 1, youngs_modulus: 1, poisson_ratio: 0}}\n"
               "bodies: [{material: m, region: {box: {min: [0, 0], max: [1, 1]}}, " + extra + "}]\n"
               "time: {steps: 0}\n"
             : "dimension: 3\ndiscretization: {spacing: 0.5}\n"
               "materials: {m: {density: 1, youngs_modulus: 1, poisson_ratio: 0}}\n"
               "bodies: [{material: m, region: {box: {min: [0, 0, 0], max: [1, 1, 1]}}, " + extra + "}]\n"
               "time: {steps: 0}\n";
}

TEST(CaseReader, InitialDisplacementGradient) {
  const CaseSpec s = read(body_case("initial_displacement_gradient: [[1e-3, 2e-3], [3e-3, 4e-6]], "
                                    "initial_displacement_origin: [0.5, -1]"));
  EXPECT_EQ(*s.time.steps, 0);  // steps: 0 evaluates the initial state only
  const BodySpec& b = s.bodies[0];
  ASSERT_TRUE(b.initial_displacement_gradient.has_value());
  Mat<3> h = Mat<3>::Zero();  // 2D: zero outside the leading 2 x 2 block
  h << 1e-3, 2e-3, 0, 3e-3, 4e-6, 0, 0, 0, 0;
  EXPECT_EQ(*b.initial_displacement_gradient, h);
  EXPECT_EQ(b.initial_displacement_origin, Vec3(0.5, -1, 0));
  const CaseSpec back = read(resolved_case_yaml(s));
  EXPECT_EQ(std::tuple(back.bodies[0].initial_displacement_gradient,
                       back.bodies[0].initial_displacement_origin),
            std::tuple(b.initial_displacement_gradient, b.initial_displacement_origin));

  struct Bad {
    std::string extra, key, message;
    int dimension = 2;
  };
  const Bad cases[] = {
      {"initial_displacement_gradient: 1e-6", "bodies.0.initial_displacement_gradient", "2 x 2 matrix"},
      {"initial_displacement_gradient: [[1, 0]]", "bodies.0.initial_displacement_gradient", "got 1 rows"},
      {"initial_displacement_gradient: [1e-6, 0]", "bodies.0.initial_displacement_gradient.0",
       "row 0 of the matrix"},
      {"initial_displacement_gradient: [[1, 0], [0]]", "bodies.0.initial_displacement_gradient.1",
       "got 1 numbers"},
      {"initial_displacement_gradient: [[1, 0], [0, x]]", "bodies.0.initial_displacement_gradient.1.1",
       "expected a number"},
      {"initial_displacement_gradient: [[1, 0], [0, 1]]", "bodies.0.initial_displacement_gradient",
       "3 x 3 matrix", 3},
      {"initial_displacement_gradient: [[-1, 0], [0, 0]]", "bodies.0.initial_displacement_gradient",
       "inverts the body"},
      {"initial_displacement_origin: [0, 0]", "bodies.0.initial_displacement_origin",
       "only with initial_displacement_gradient"},
      {"initial_displacement_gradient: [[0, 0], [0, 0]], initial_displacement_origin: [0, 0, 0]",
       "bodies.0.initial_displacement_origin", "vector [x, y]"},
      {"rigid: true, initial_displacement_gradient: [[0, 0], [0, 0]]",
       "bodies.0.initial_displacement_gradient", "rigid body"},
  };
  for (const Bad& bad : cases) {
    SCOPED_TRACE(bad.extra);
    const InputError e = read_error(body_case(bad.extra, bad.dimension));
    EXPECT_EQ(e.key(), bad.key);
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find(bad.message), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace perifrac
