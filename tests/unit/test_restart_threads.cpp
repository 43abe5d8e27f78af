// A checkpoint written on one OpenMP thread count continues on another (issue 20: LAMMPS and
// Peridigm users report restarts that are not readable at another rank count): K steps on
// 1 thread + restart on 2, and K on 2 + restart on 1, end with the state_hash of 2K
// straight steps on 1 thread, for every case of restart_support.hpp. The sweeps are
// deterministic for any thread count by design; this is what shows it across a restart.
// So that it can fail, each run is checked to have used the threads it was given and the
// state to have moved on from the checkpoint.
#include <gtest/gtest.h>

#include <string>

#include "cli_support.hpp"
#include "restart_support.hpp"

namespace perifrac {
namespace {

using namespace cli;           // the helpers of cli_support.hpp
using namespace restart_test;  // the cases and helpers of restart_support.hpp

// The thread count the run's summary.json reports and the log line names.
void expect_threads(const Result& run, const fs::path& out, int threads) {
  EXPECT_TRUE(contains(run.err, std::to_string(threads) + " threads ->")) << run.err;
  EXPECT_EQ(read_json(out / "summary.json").value("threads", -1), threads);
}

class RestartThreads : public ::testing::TestWithParam<RestartCase> {};

TEST_P(RestartThreads, CheckpointContinuesOnAnotherThreadCount) {
  const RestartCase& c = GetParam();
  TempDir dir;
  write(dir / "case.yaml", c.yaml);
  const std::string input = (dir / "case.yaml").string();
  const fs::path straight = dir / "straight";
  run_with(dir, {"run", input, "-o", straight.string()}, {set_end(c, 2 * c.k)}, c.exit_code, 1);
  const std::string end_hash = hash_in(straight);
  ASSERT_NE(end_hash, "none");

  struct Split {
    const char* name;
    int before, after;  // threads up to the checkpoint, and after the restart
  };
  for (const Split split : {Split{"one_then_two", 1, 2}, Split{"two_then_one", 2, 1}}) {
    SCOPED_TRACE(split.name);
    const fs::path out = dir / split.name;
    const Result first = run_with(dir, {"run", input, "-o", out.string()},
                                  {set_end(c, c.k), "output.checkpoint_every=" + std::to_string(c.k)},
                                  c.exit_code, split.before);
    expect_threads(first, out, split.before);
    const std::string checkpoint_hash = hash_in(out);
    EXPECT_NE(checkpoint_hash, end_hash) << "the state must move on after the checkpoint";

    const Result restarted = run_with(dir, {"run", "--restart", out.string()}, {set_end(c, 2 * c.k)},
                                      c.exit_code, split.after);
    EXPECT_TRUE(contains(restarted.err, "restarting from")) << restarted.err;
    expect_threads(restarted, out, split.after);
    EXPECT_EQ(read_json(out / "summary.json").value("restarted_from_step", -1L), c.k);
    EXPECT_EQ(hash_in(out), end_hash);
  }
}

INSTANTIATE_TEST_SUITE_P(Cli, RestartThreads, ::testing::ValuesIn(restart_cases()),
                         [](const ::testing::TestParamInfo<RestartCase>& param) {
                           return param.param.name;
                         });

}  // namespace
}  // namespace perifrac
