// The case reader: --set and --unset overrides, and the form of its errors.
#include <gtest/gtest.h>

#include <filesystem>

#include "case_reader_support.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

using namespace case_test;
namespace fs = std::filesystem;

TEST(CaseOverrides, SetValuesBeforeValidation) {
  const CaseSpec s = read(kCase2D, {"time.steps=10", "bodies.0.rigid=true", "time.safety_factor=0.5",
                                    "materials.rock.density=2600", "output.fields=[damage]",
                                    "bodies.1.region={box: {min: [0, 0], max: [2, 2]}}",
                                    "regions.top.box.max=[0.1, 0.2]"});
  EXPECT_EQ(*s.time.steps, 10);
  EXPECT_TRUE(s.bodies[0].rigid);
  EXPECT_DOUBLE_EQ(s.time.safety_factor, 0.5);
  EXPECT_DOUBLE_EQ(s.materials.at("rock").density, 2600);
  EXPECT_EQ(s.output.fields, std::vector<std::string>{"damage"});
  EXPECT_EQ(shape_of<BoxShape>(s.bodies[1].region).max, Vec3(2, 2, 0));
  EXPECT_EQ(shape_of<BoxShape>(s.boundaries[1].region).max, Vec3(0.1, 0.2, 0));
}

TEST(CaseOverrides, CreateKeysAndAppend) {
  const CaseSpec s = read(kMinimal, {"time.dt=1e-6", "output.frame_every=5", "damping=2",
                                     "boundary_conditions.0.region=everywhere_alias",
                                     "boundary_conditions.0.fixed=[y]",
                                     "regions.everywhere_alias={everywhere: {}}"});
  EXPECT_DOUBLE_EQ(*s.time.dt, 1e-6);
  EXPECT_EQ(s.output.frame_every, 5);
  EXPECT_EQ(s.output.series_every, 5);
  EXPECT_DOUBLE_EQ(s.damping, 2);
  ASSERT_EQ(s.boundaries.size(), 1u);
  EXPECT_TRUE(s.boundaries[0].fixed[1]);
}

TEST(CaseOverrides, ErrorsNameTheOverride) {
  struct Bad {
    std::string assignment, key, message;
  };
  const Bad cases[] = {
      {"materials.rock.densty=1", "materials.rock.densty", "did you mean 'density'?"},
      {"tme.steps=1", "tme.steps", "did you mean 'time'?"},
      {"bodies.x.rigid=true", "bodies.x.rigid", "numeric index"},
      {"bodies.5.rigid=true", "bodies.5.rigid", "out of range"},
      {"dimension.x=1", "dimension.x", "takes a value"},
      {"time.steps", "time.steps", "KEY=VALUE"},
      {"time.steps=[1", "time.steps", "invalid YAML"},
      {"time.steps=-1", "time.steps", "steps must be >= 0"},
      {"discretization.spacing=abc", "discretization.spacing", "expected a number"},
      {"time={stepz: 1}", "time.stepz", "did you mean 'steps'?"},
      {"materials.rock.model=pmb", "materials.rock.poisson_ratio", "fixed Poisson ratio"},
  };
  for (const Bad& bad : cases) {
    SCOPED_TRACE(bad.assignment);
    const InputError e = read_error(kCase2D, {bad.assignment});
    EXPECT_EQ(e.file(), bad.key == "materials.rock.poisson_ratio" ? "case.yaml" : "--set");
    EXPECT_EQ(e.key(), bad.key);
    EXPECT_NE(std::string(e.what()).find(bad.message), std::string::npos) << e.what();
  }
  const InputError e = read_error(kCase2D, {"discretization.spacing=-1"});
  EXPECT_EQ(std::string(e.what()),
            "--set: error: spacing must be > 0, got -1 (key: discretization.spacing)");
}

TEST(CaseOverrides, StepsAndEndTimeReplaceEachOther) {
  // A case takes exactly one of steps and end_time; --set of one replaces the other.
  const CaseSpec by_time = read(kMinimal, {"time.end_time=2e-3"});
  EXPECT_FALSE(by_time.time.steps.has_value());
  EXPECT_DOUBLE_EQ(*by_time.time.end_time, 2e-3);
  const std::string timed = std::string(kMinimal).replace(std::string(kMinimal).find("{steps: 1}"),
                                                          10, "{end_time: 1e-3}");
  const CaseSpec by_steps = read(timed, {"time.steps=7"});
  EXPECT_EQ(*by_steps.time.steps, 7);
  EXPECT_FALSE(by_steps.time.end_time.has_value());
}

TEST(CaseOverrides, UnsetRemovesAKeySoItsDefaultApplies) {
  const CaseSpec s = read_case_text(kCase2D, "case.yaml", {}, {"materials.rock.influence_alpha"});
  EXPECT_DOUBLE_EQ(s.materials.at("rock").influence.alpha, 0.4);
  // Unset first, then set: the --set wins.
  const CaseSpec both = read_case_text(kCase2D, "case.yaml", {"materials.rock.density=2700"},
                                       {"materials.rock.density"});
  EXPECT_DOUBLE_EQ(both.materials.at("rock").density, 2700);
  // Unsetting a required key is the reader's "missing required key".
  try {
    read_case_text(kMinimal, "case.yaml", {}, {"time"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("time"), std::string::npos) << e.what();
  }
  struct Bad {
    std::string path, message;
  };
  const Bad cases[] = {{"materials.rock.densty", "did you mean 'density'?"},
                       {"materials.steel.influence_alpha", "not in the case file"},
                       {"bodies.0", "not an element of a list"}};
  for (const Bad& bad : cases) {
    SCOPED_TRACE(bad.path);
    try {
      read_case_text(kCase2D, "case.yaml", {}, {bad.path});
      FAIL() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "--unset");
      EXPECT_EQ(e.key(), bad.path);
      EXPECT_NE(std::string(e.what()).find(bad.message), std::string::npos) << e.what();
    }
  }
}

TEST(CaseErrors, MessageFormatAndPosition) {
  const InputError e = read_error(std::string(kMinimal) + "damping: -1\n");
  EXPECT_EQ(std::string(e.what()), "case.yaml:6:10: error: damping must be >= 0, got -1 (key: damping)");
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.column(), 10);

  const InputError syntax = read_error("dimension: 2\ntime: {steps: 1\n");
  EXPECT_EQ(syntax.line(), 3);
  EXPECT_EQ(syntax.file(), "case.yaml");
  EXPECT_EQ(std::string(syntax.what()).rfind("case.yaml:3:", 0), 0u) << syntax.what();
}

TEST(CaseErrors, NonexistentFile) {
  try {
    read_case("/nonexistent/dir/case.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/case.yaml: error: cannot open");
    EXPECT_EQ(e.line(), 0);
  }
  EXPECT_THROW(read_case(fs::temp_directory_path().string()), InputError);  // a directory
}

TEST(CaseErrors, DefaultNamesMustStayUnique) {
  const InputError e = read_error(std::string(kMinimal) +
                                  "boundary_conditions:\n  - {name: bc1, region: {everywhere: {}}}\n"
                                  "  - {region: {everywhere: {}}}\n");
  EXPECT_EQ(e.key(), "boundary_conditions.1");
  EXPECT_EQ(e.line(), 8);
}

}  // namespace
}  // namespace perifrac
