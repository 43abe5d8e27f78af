// Checkpoints and `perifrac run --restart DIR` as the user runs them (docs/output.md,
// "Checkpoints and restart"), for a solid dynamic run with fracture (2D and 3D), a static
// (ADR) run, a coupled fluid run with inflow and a contact run: 2K steps straight and K
// steps + restart + K steps end with the same state_hash and the same series.csv; so does
// a run stopped by SIGTERM at whatever step it had reached and restarted. A checkpoint write killed halfway
// leaves the previous checkpoint restartable; a truncated or foreign checkpoint exits 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cstdlib>
#include <ostream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "restart_support.hpp"
#include "perifrac/io/checkpoint_file.hpp"

namespace perifrac {
namespace {

using namespace cli;  // the helpers of cli_support.hpp
using namespace restart_test;  // the cases and helpers of restart_support.hpp
namespace fs = std::filesystem;

class Restart : public ::testing::TestWithParam<RestartCase> {};

TEST_P(Restart, SplitRunMatchesStraightRun) {
  const RestartCase& c = GetParam();
  TempDir dir;
  write(dir / "case.yaml", c.yaml);
  const std::string input = (dir / "case.yaml").string();
  const fs::path straight = dir / "straight", split = dir / "split";
  run_with(dir, {"run", input, "-o", straight.string()}, {set_end(c, 2 * c.k)}, c.exit_code);
  run_with(dir, {"run", input, "-o", split.string()},
           {set_end(c, c.k), "output.checkpoint_every=" + std::to_string(c.k)}, c.exit_code);
  ASSERT_TRUE(fs::exists(split / "checkpoint.h5"));
  const nlohmann::json first = read_json(split / "summary.json");
  EXPECT_EQ(first["checkpoints"].value("last_step", -1L), c.k);
  const auto slabs = [&split] {
    return CheckpointReader((split / "checkpoint.h5").string())
        .read_scalar<std::int64_t>("fluid/inflow/inlet_0/slabs_created");
  };
  const std::int64_t slabs_at_k = c.name == "fluid_inflow" ? slabs() : 0;
  const Result restarted = run_with(dir, {"run", "--restart", split.string()}, {set_end(c, 2 * c.k)}, c.exit_code);
  EXPECT_TRUE(contains(restarted.err, "restarting from")) << restarted.err;

  const nlohmann::json summary = read_json(split / "summary.json");
  EXPECT_EQ(summary.value("steps", -1L), 2 * c.k);
  EXPECT_EQ(summary.value("restarted_from_step", -1L), c.k);
  EXPECT_EQ(hash_in(split), hash_in(straight));
  EXPECT_NE(hash_in(straight), "none");
  // The output continues where it was: the same rows, the same frames in the .pvd.
  EXPECT_EQ(slurp(split / "series.csv"), slurp(straight / "series.csv"));
  EXPECT_EQ(slurp(split / "case.pvd"), slurp(straight / "case.pvd"));
  EXPECT_EQ(files_in(split / "frames", ".vtu").size(), files_in(straight / "frames", ".vtu").size());
  // What the checkpoint had to carry over happened before it and goes on after it.
  if (c.name.rfind("solid_dynamic", 0) == 0) {  // bonds break
    EXPECT_GT(first.value("broken_bonds", 0L), 0);
    EXPECT_GT(summary.value("broken_bonds", 0L), first.value("broken_bonds", 0L));
  }
  if (c.name == "fluid_inflow") {  // the inlet adds rows of points
    EXPECT_GT(slabs_at_k, 0);
    EXPECT_GT(slabs(), slabs_at_k);
    EXPECT_GT(summary.value("fluid_points", 0L), first.value("fluid_points", 0L));
  }
  if (c.name == "contact") {  // the bodies touch, the list is rebuilt
    EXPECT_GT(first["contact"].value("max_pairs", 0L), 0);
    EXPECT_GT(summary["contact"].value("rebuilds", 0L), first["contact"].value("rebuilds", 0L));
  }
}

TEST_P(Restart, SigtermThenRestartMatchesStraightRun) {
  const RestartCase& c = GetParam();
  TempDir dir;
  write(dir / "case.yaml", c.yaml);
  const std::string input = (dir / "case.yaml").string();
  const fs::path stopped = dir / "stopped", straight = dir / "straight";
  // A run far longer than the test; SIGTERM once frame 1 (step 30 or 50) is on disk, at whatever
  // step it has reached by then. No checkpoint_every: the signal alone writes one.
  const pid_t pid = start_perifrac({"run", input, "-o", stopped.string(), "--set", set_end(c, 100000000)}, dir);
  ASSERT_GT(pid, 0);
  const bool stepping = wait_for([&] { return fs::exists(stopped / "frames" / "case_000001.vtu"); }, 120);
  ::kill(pid, stepping ? SIGTERM : SIGKILL);
  int status = 0;
  const bool ended = wait_for([&] { return ::waitpid(pid, &status, WNOHANG) == pid; }, 120);
  if (!ended) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  ASSERT_TRUE(stepping && ended) << slurp(dir / "stderr.txt");
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 5) << slurp(dir / "stderr.txt");
  const long at = read_json(stopped / "summary.json").value("steps", -1L);
  ASSERT_GE(at, 30);
  EXPECT_EQ(read_json(stopped / "summary.json")["checkpoints"].value("last_step", -1L), at);

  const long end = at + c.k / 2;
  run_with(dir, {"run", "--restart", stopped.string()}, {set_end(c, end)}, c.exit_code);
  run_with(dir, {"run", input, "-o", straight.string()}, {set_end(c, end)}, c.exit_code);
  EXPECT_EQ(read_json(stopped / "summary.json").value("steps", -1L), end);
  EXPECT_EQ(hash_in(stopped), hash_in(straight)) << "stopped at step " << at;
}

INSTANTIATE_TEST_SUITE_P(Cli, Restart, ::testing::ValuesIn(restart_cases()),
                         [](const ::testing::TestParamInfo<RestartCase>& param) { return param.param.name; });

// PERIFRAC_FAULT for the runs started while it lives.
class FaultInjection {
 public:
  explicit FaultInjection(const char* what) { ::setenv("PERIFRAC_FAULT", what, 1); }
  ~FaultInjection() { ::unsetenv("PERIFRAC_FAULT"); }
};

TEST(Checkpoint, KilledWriteLeavesThePreviousCheckpointRestartable) {
  TempDir dir;
  write(dir / "case.yaml", kSolid);
  const std::string input = (dir / "case.yaml").string();
  const fs::path killed = dir / "killed", straight = dir / "straight";
  {
    // Checkpoints at steps 100 and 200; the second write dies halfway, as kill -9 would.
    const FaultInjection fault("checkpoint_write:2");
    const Result r = perifrac({"run", input, "-o", killed.string(), "--set", "time.steps=300", "--set",
                               "output.checkpoint_every=100"}, dir);
    EXPECT_EQ(r.code, 128 + SIGKILL) << "not killed: " << r.err;  // as the shell reports a kill
  }
  std::vector<std::string> temporaries;
  for (const auto& entry : fs::directory_iterator(killed))
    if (entry.path().filename().string().rfind("checkpoint.h5.tmp.", 0) == 0)
      temporaries.push_back(entry.path().filename().string());
  EXPECT_EQ(temporaries.size(), 1u) << "the killed write's partial file";
  EXPECT_EQ(CheckpointReader((killed / "checkpoint.h5").string()).read_scalar<std::int64_t>("clock/step"), 100);

  run_with(dir, {"run", "--restart", killed.string()}, {}, 0);
  run_with(dir, {"run", input, "-o", straight.string()}, {"time.steps=300"}, 0);
  EXPECT_EQ(hash_in(killed), hash_in(straight));
  EXPECT_FALSE(fs::exists(killed / temporaries.front())) << "a restart removes dead temporaries";
}

TEST(Checkpoint, TruncatedOrForeignCheckpointExitsTwoNamingIt) {
  TempDir dir;
  write(dir / "case.yaml", kTinyCase);
  const fs::path out = dir / "out";
  run_with(dir, {"run", (dir / "case.yaml").string(), "-o", out.string()}, {"output.checkpoint_every=10"}, 0);
  const fs::path file = out / "checkpoint.h5";
  const std::string intact = slurp(file);
  auto restart_fails = [&](const std::string& why) {
    const Result r = perifrac({"run", "--restart", out.string()}, dir);
    EXPECT_EQ(r.code, 2) << why << ": " << r.err;
    EXPECT_EQ(r.err.rfind(file.string() + ": error: ", 0), 0u) << why << ": " << r.err;
  };
  fs::resize_file(file, intact.size() / 2);
  restart_fails("truncated to half");
  fs::resize_file(file, 10);
  restart_fails("truncated to 10 bytes");
  write(file, kTinyCase);
  restart_fails("a case file, not a checkpoint");
  {
    CheckpointWriter other(file.string());  // HDF5, but no perifrac checkpoint
    other.write("temperature", std::vector<double>{300, 301});
    other.commit();
  }
  restart_fails("another program's HDF5 file");
  fs::remove(file);
  restart_fails("no checkpoint at all");
  write(file, intact);
  const Result again = perifrac({"run", "--restart", out.string(), "--set", "time.steps=30"}, dir);
  EXPECT_EQ(again.code, 0) << "the intact file restarts: " << again.err;
}

TEST(Checkpoint, RestartChangesOnlyTheEndAndTheOutput) {
  TempDir dir;
  write(dir / "case.yaml", kTinyCase);
  const fs::path out = dir / "out";
  run_with(dir, {"run", (dir / "case.yaml").string(), "-o", out.string()}, {"output.checkpoint_every=20"}, 0);
  const Result physics = perifrac({"run", "--restart", out.string(), "--set", "materials.m.density=2000"}, dir);
  EXPECT_EQ(physics.code, 2) << physics.err;
  EXPECT_TRUE(contains(physics.err, "materials.m.density")) << physics.err;
  const Result earlier = perifrac({"run", "--restart", out.string(), "--set", "time.steps=10"}, dir);
  EXPECT_EQ(earlier.code, 2) << earlier.err;
  EXPECT_TRUE(contains(earlier.err, "before the checkpoint's step 20")) << earlier.err;
  const Result both = perifrac({"run", (dir / "case.yaml").string(), "--restart", out.string()}, dir);
  EXPECT_EQ(both.code, 2) << both.err;
  // A later end and another output interval are a continuation.
  run_with(dir, {"run", "--restart", out.string()}, {"time.steps=30", "output.frame_every=5"}, 0);
  EXPECT_EQ(read_json(out / "summary.json").value("steps", -1L), 30);
}

TEST(Checkpoint, EndTimeExtendsAFinishedRun) {
  TempDir dir;
  write(dir / "case.yaml", kSolid);
  const std::string input = (dir / "case.yaml").string();
  const fs::path split = dir / "split", straight = dir / "straight";
  run_with(dir, {"run", input, "-o", split.string(), "--unset", "time.steps"},
           {"time.end_time=4e-5", "output.checkpoint_every=1000"}, 0);
  run_with(dir, {"run", "--restart", split.string()}, {"time.end_time=8e-5"}, 0);
  run_with(dir, {"run", input, "-o", straight.string(), "--unset", "time.steps"}, {"time.end_time=8e-5"}, 0);
  EXPECT_EQ(hash_in(split), hash_in(straight));
  EXPECT_GT(read_json(split / "summary.json").value("restarted_from_step", -1L), 0);
}

TEST(Checkpoint, WallClockIntervalWritesCheckpoints) {
  TempDir dir;
  write(dir / "case.yaml", kTinyCase);
  const fs::path out = dir / "out";
  // Any step takes longer than a microsecond: a checkpoint after every step.
  run_with(dir, {"run", (dir / "case.yaml").string(), "-o", out.string()},
           {"output.checkpoint_wall_seconds=1e-6"}, 0);
  const nlohmann::json checkpoints = read_json(out / "summary.json")["checkpoints"];
  EXPECT_EQ(checkpoints.value("written", 0L), 20);
  EXPECT_EQ(checkpoints.value("last_step", -1L), 20);
  EXPECT_GT(checkpoints.value("bytes", 0L), 0);
}

}  // namespace
}  // namespace perifrac
