// The `perifrac` command as a user runs it: exit codes (0 done, 2 bad input,
// 3 numerical failure), messages on stderr, and the output folder. Runs the
// real executable through the shell, with stdout and stderr captured to files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bad_input_support.hpp"
#include "cli_support.hpp"

namespace perifrac {
namespace {

using namespace cli;  // the helpers of cli_support.hpp
namespace fs = std::filesystem;

// ---- every tests/bad_input, tests/bad_input_setup and tests/bad_input_run file: exit 2, its message on stderr
// (FILE:LINE:COL: error: ..., with "(key: KEY...)" where the file names a key), no output
// folder ----

using bad_input::BadInput;

std::vector<BadInput> bad_files() {
  std::vector<BadInput> out = bad_input::files("bad_input");
  for (const char* dir : {"bad_input_setup", "bad_input_run"})
    for (const BadInput& bad : bad_input::files(dir)) out.push_back(bad);
  return out;
}

class BadInputCommand : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputCommand, ExitsTwoWithItsMessage) {
  const BadInput& bad = GetParam();
  ASSERT_GT(bad.line, 0) << bad.path << ": first line must be '# expect: LINE [KEY]'";
  TempDir dir;
  const Result r = perifrac({"run", bad.path.string(), "-o", (dir / "out").string()}, dir);
  EXPECT_EQ(r.code, 2) << r.err;
  // The message is the first line of stderr: nothing is printed before the case is read
  // and set up.
  const std::string message = r.err.substr(0, r.err.find('\n'));
  const std::string prefix = bad.path.string() + ":" + std::to_string(bad.line) + ":";
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << r.err;
  EXPECT_TRUE(contains(message, ": error: ")) << r.err;
  const std::size_t key = message.rfind(" (key: ");
  if (bad.key.empty()) {
    EXPECT_EQ(key, std::string::npos) << r.err;
  } else {
    ASSERT_NE(key, std::string::npos) << r.err;
    EXPECT_TRUE(contains(message.substr(key), bad.key)) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out")) << "a rejected case must not create its output folder";
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInputCommand, ::testing::ValuesIn(bad_files()),
                         [](const ::testing::TestParamInfo<BadInput>& param) {
                           return bad_input::test_name(param.param);
                         });

// Every file of both folders is a test above (not only some of them).
TEST(Cli, EveryBadInputIsChecked) {
  const int files = bad_input::entries("bad_input") + bad_input::entries("bad_input_setup") +
                    bad_input::entries("bad_input_run");
  EXPECT_GT(bad_input::entries("bad_input_setup"), 0);
  EXPECT_GT(bad_input::entries("bad_input_run"), 0);
  EXPECT_EQ(bad_input::tests_in_suite("Cli/BadInputCommand"), files);
  EXPECT_EQ(bad_input::tests_in_suite("Cli/BadSetupCheck"),
            bad_input::entries("bad_input_setup") + bad_input::entries("bad_input_run"));
}

// `check` rejects what the run rejects before its first step (tests/bad_input_setup: the
// inflow; tests/bad_input_run: step counts, unknown output fields), with the same
// FILE:LINE:COL: message and exit 2.
class BadSetupCheck : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadSetupCheck, ExitsTwoWithItsMessage) {
  const BadInput& bad = GetParam();
  TempDir dir;
  const Result r = perifrac({"check", bad.path.string()}, dir);
  EXPECT_EQ(r.code, 2) << r.err;
  const std::string prefix = bad.path.string() + ":" + std::to_string(bad.line) + ":";
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
  EXPECT_TRUE(contains(r.err.substr(0, r.err.find('\n')), "(key: " + bad.key)) << r.err;
}

std::vector<BadInput> setup_files() {
  std::vector<BadInput> out = bad_input::files("bad_input_setup");
  for (const BadInput& bad : bad_input::files("bad_input_run")) out.push_back(bad);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Cli, BadSetupCheck, ::testing::ValuesIn(setup_files()),
                         [](const ::testing::TestParamInfo<BadInput>& param) {
                           return bad_input::test_name(param.param);
                         });

TEST(Cli, CheckRejectsABadCase) {
  TempDir dir;
  const fs::path bad = fs::path(PERIFRAC_SOURCE_DIR) / "tests/bad_input/unknown_key.yaml";
  const Result r = perifrac({"check", bad.string()}, dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, bad.string() + ":")) << r.err;
}

TEST(Cli, CheckDescribesTheExample) {
  TempDir dir;
  const fs::path example = fs::path(PERIFRAC_SOURCE_DIR) / "examples/plate_tension.yaml";
  const Result r = perifrac({"check", example.string()}, dir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "points")) << r.out;
  EXPECT_TRUE(contains(r.out, "bonds")) << r.out;
}

TEST(Cli, UnknownOptionIsABadInvocation) {
  TempDir dir;
  EXPECT_EQ(perifrac({"run", "--no-such-option"}, dir).code, 2);
}

TEST(Cli, RunWritesTheOutputFolder) {
  TempDir dir;
  write(dir / "tiny.yaml", kTinyCase);
  const fs::path out = dir / "out";
  const Result r = perifrac({"run", (dir / "tiny.yaml").string(), "-o", out.string()}, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(out / "case.resolved.yaml"));
  EXPECT_TRUE(fs::is_regular_file(out / "series.csv"));
  EXPECT_TRUE(fs::is_regular_file(out / "tiny.pvd"));
  EXPECT_EQ(files_in(out / "frames", ".vtu").size(), 3u);  // steps 0, 10, 20
  const nlohmann::json summary = read_json(out / "summary.json");
  for (const char* key : {"points", "bonds", "steps", "dt", "wall_seconds", "point_steps_per_second"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary.value("status", ""), "completed");
  EXPECT_EQ(summary.value("points", 0L), 100);
  EXPECT_EQ(summary.value("steps", 0L), 20);

  // The resolved case reproduces the run.
  const Result again = perifrac({"run", (out / "case.resolved.yaml").string(), "-o",
                                 (dir / "again").string()}, dir);
  ASSERT_EQ(again.code, 0) << again.err;
  const nlohmann::json second = read_json(dir / "again" / "summary.json");
  EXPECT_EQ(second["points"], summary["points"]);
  EXPECT_EQ(second["bonds"], summary["bonds"]);
}

TEST(Cli, RunLogShowsFractureState) {
  TempDir dir;
  write(dir / "tiny.yaml", kTinyCase);
  const Result r = perifrac({"run", (dir / "tiny.yaml").string(), "-o", (dir / "out").string()}, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  // The log (every 10 % off a terminal) and the final line carry the fracture state.
  EXPECT_TRUE(contains(r.err, "broken bonds ")) << r.err;
  EXPECT_TRUE(contains(r.err, "max damage ")) << r.err;
  EXPECT_TRUE(contains(r.err, "20 steps, t = ")) << r.err;
}

TEST(Cli, UnsetAndStepsReplacingEndTime) {
  TempDir dir;
  write(dir / "tiny.yaml", kTinyCase);
  const fs::path out = dir / "out";
  const Result r = perifrac({"run", (dir / "tiny.yaml").string(), "-o", out.string(), "--set",
                             "time.end_time=1", "--set", "time.steps=3"}, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_json(out / "summary.json").value("steps", 0L), 3);
  const Result bad = perifrac({"check", (dir / "tiny.yaml").string(), "--unset", "time.stepz"}, dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(contains(bad.err, "--unset: error:")) << bad.err;
}

TEST(Cli, ZeroStepsWritesTheInitialState) {
  TempDir dir;
  write(dir / "tiny.yaml", kTinyCase);
  const fs::path out = dir / "out";
  const Result r = perifrac({"run", (dir / "tiny.yaml").string(), "-o", out.string(), "--set",
                             "time.steps=0", "--set", "output.frame_every=0"}, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(files_in(out / "frames", ".vtu").size(), 1u);
  const nlohmann::json summary = read_json(out / "summary.json");
  EXPECT_EQ(summary.value("status", ""), "completed");
  EXPECT_EQ(summary.value("steps", -1L), 0);
  // One series row, at t = 0, with the strain energy of the pre-strain in it.
  std::istringstream series(slurp(out / "series.csv"));
  std::string header, row, extra;
  std::getline(series, header);
  std::getline(series, row);
  EXPECT_FALSE(std::getline(series, extra) && !extra.empty()) << "one row only";
  std::istringstream names(header), values(row);
  std::string name, value;
  double strain_energy = -1;
  while (std::getline(names, name, ',') && std::getline(values, value, ','))
    if (name == "strain_energy") strain_energy = std::stod(value);
  EXPECT_EQ(row.rfind("0,0,", 0), 0u) << row;  // step 0, t = 0
  EXPECT_GT(strain_energy, 0) << header << "\n" << row;
}

TEST(Cli, UnstableTimeStepExitsThree) {
  TempDir dir;
  write(dir / "tiny.yaml", kTinyCase);
  const fs::path out = dir / "out";
  // dt several times the stable step (about 7e-7 s here): the pre-strain blows up.
  const Result r = perifrac({"run", (dir / "tiny.yaml").string(), "-o", out.string(), "--set",
                             "time.dt=3e-6", "--set", "time.steps=500", "--set",
                             "output.frame_every=1"}, dir);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(contains(r.err, "at step ")) << r.err;
  EXPECT_TRUE(contains(r.err, "point ")) << r.err;
  const nlohmann::json summary = read_json(out / "summary.json");
  EXPECT_EQ(summary.value("status", ""), "failed");
  EXPECT_TRUE(summary.contains("message"));
  EXPECT_LT(summary.value("steps", 500L), 500);

  const std::vector<fs::path> frames = files_in(out / "frames", ".vtu");
  ASSERT_FALSE(frames.empty());
  const std::string last = slurp(frames.back());
  EXPECT_EQ(last.rfind("<?xml", 0), 0u) << frames.back();
  std::string end = last;
  while (!end.empty() && std::isspace(static_cast<unsigned char>(end.back()))) end.pop_back();
  EXPECT_TRUE(end.ends_with("</VTKFile>")) << frames.back();
  // The collection lists exactly the frames on disk, and no temporary file is left.
  const std::string pvd = slurp(out / "tiny.pvd");
  for (const fs::path& frame : frames)
    EXPECT_TRUE(contains(pvd, "frames/" + frame.filename().string())) << frame;
  for (const auto& entry : fs::recursive_directory_iterator(out))
    EXPECT_FALSE(contains(entry.path().filename().string(), ".tmp.")) << entry.path();
}

}  // namespace
}  // namespace perifrac

namespace perifrac {
namespace {

// Fluid probes (docs/case-file.md): a hydrostatic column at t = 0.
const char* kFluidProbeCase = R"(dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - {name: tank, material: m, rigid: true, region: {box: {min: [-0.03, -0.03], max: [0.23, 0]}}}
fluids:
  - {name: water, region: {box: {min: [0, 0], max: [0.2, 0.2]}}, rho0: 1000, sound_speed: 20,
     hydrostatic_initial: true}
gravity: [0, -10]
time: {steps: 0}
probes:
  - {name: front, field: fluid_front, axis: x}
  - {name: top, field: fluid_front, axis: y, min_neighbours: 1000}
  - {name: mid, field: pressure, point: [0.1, 0.1]}
  - {name: dry, field: pressure, point: [1, 1]}
)";

TEST(Cli, FluidProbesInTheSeries) {
  TempDir dir;
  write(dir / "fluid.yaml", kFluidProbeCase);
  const fs::path out = dir / "out";
  const Result r = perifrac({"run", (dir / "fluid.yaml").string(), "-o", out.string()}, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream series(slurp(out / "series.csv"));
  std::string header, row;
  std::getline(series, header);
  std::getline(series, row);
  std::istringstream names(header), values(row);
  std::string name, value;
  std::map<std::string, double> v;
  while (std::getline(names, name, ',') && std::getline(values, value, ',')) v[name] = std::stod(value);
  ASSERT_TRUE(v.count("front_front_x") && v.count("top_front_y") && v.count("mid_pressure") &&
              v.count("mid_support") && v.count("dry_pressure") && v.count("dry_support"))
      << header;
  EXPECT_NEAR(v["front_front_x"], 0.195, 1e-12);  // the last column of nodes
  EXPECT_NEAR(v["top_front_y"], 0.195, 1e-12);    // no point has 1000 neighbours: the top
  // Interior, symmetric support: the average of the linear hydrostatic field is its value.
  EXPECT_NEAR(v["mid_pressure"], 1000 * 10 * 0.1, 0.02 * 1000) << row;
  EXPECT_NEAR(v["mid_support"], 1.0, 0.02);
  EXPECT_EQ(v["dry_pressure"], 0.0);
  EXPECT_EQ(v["dry_support"], 0.0);
}

}  // namespace
}  // namespace perifrac
