// Writes that fail (issue 20, part 5), faked by PERIFRAC_FAIL_WRITE (io/write_fault.hpp): the
// writers throw as for a real failed write and keep the previous file; a run whose frame,
// series.csv or checkpoint write fails exits 1 with a message naming the file, summary.json
// says "failed" with that message, and the files written before are intact (the frames
// byte for byte as in a run without the fault, the previous checkpoint restarts to the
// state_hash of a run that never failed).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "perifrac/io/atomic_file.hpp"
#include "perifrac/io/checkpoint_file.hpp"
#include "restart_support.hpp"

namespace perifrac {
namespace {

using namespace cli;           // the helpers of cli_support.hpp
using namespace restart_test;  // run_with, hash_in
namespace fs = std::filesystem;

// PERIFRAC_FAIL_WRITE for this process and the runs it starts while this lives.
class FailWrite {
 public:
  explicit FailWrite(const char* part) { ::setenv("PERIFRAC_FAIL_WRITE", part, 1); }
  ~FailWrite() { ::unsetenv("PERIFRAC_FAIL_WRITE"); }
  FailWrite(const FailWrite&) = delete;
  FailWrite& operator=(const FailWrite&) = delete;
};

// The names of the folder's files that are some writer's temporary (NAME.tmp.PID).
std::vector<std::string> temporaries_in(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.path().filename().string().find(".tmp.") != std::string::npos)
      found.push_back(entry.path().string());
  return found;
}

// The failed run's summary.json: "failed", its message the error's, naming `file`.
void expect_failed_summary(const fs::path& out, const Result& run, const std::string& file) {
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_TRUE(contains(run.err, "perifrac: error: ") && contains(run.err, file)) << run.err;
  const nlohmann::json summary = read_json(out / "summary.json");
  EXPECT_EQ(summary.value("status", std::string()), "failed");
  EXPECT_TRUE(contains(summary.value("message", std::string()), file)) << summary.dump(2);
  EXPECT_TRUE(temporaries_in(out).empty()) << temporaries_in(out).front();
}

TEST(WriteFault, AtomicWriteFailsAndKeepsThePreviousFile) {
  TempDir dir;
  const fs::path file = dir / "frame.vtu";
  write_file_atomically(file.string(), "previous");
  {
    const FailWrite fault("frame.vtu");
    EXPECT_THROW(write_file_atomically(file.string(), "next"), std::runtime_error);
    write_file_atomically((dir / "other.csv").string(), "unaffected");  // another name
  }
  EXPECT_EQ(slurp(file), "previous");
  EXPECT_EQ(slurp(dir / "other.csv"), "unaffected");
  EXPECT_TRUE(temporaries_in(dir.path()).empty());
  write_file_atomically(file.string(), "next");  // the fault gone, the write goes through
  EXPECT_EQ(slurp(file), "next");
}

TEST(WriteFault, CheckpointCommitFailsAndKeepsThePreviousCheckpoint) {
  TempDir dir;
  const std::string file = (dir / "checkpoint.h5").string();
  auto write_step = [&file](std::int64_t step) {
    CheckpointWriter writer(file);
    writer.write_scalar("clock/step", step);
    writer.commit();
  };
  write_step(10);
  {
    const FailWrite fault("checkpoint.h5");
    try {
      write_step(20);
      ADD_FAILURE() << "the commit went through";
    } catch (const std::runtime_error& error) {
      EXPECT_TRUE(contains(error.what(), file)) << error.what();
    }
  }
  EXPECT_EQ(CheckpointReader(file).read_scalar<std::int64_t>("clock/step"), 10);
  EXPECT_TRUE(temporaries_in(dir.path()).empty());
}

// kTinyCase writes frames at steps 0, 10 and 20; the third one fails.
TEST(WriteFault, FailedFrameWriteExitsOneAndKeepsTheEarlierFrames) {
  TempDir dir;
  write(dir / "case.yaml", kTinyCase);
  const std::string input = (dir / "case.yaml").string();
  const fs::path failed = dir / "failed", clean = dir / "clean";
  Result run;
  {
    const FailWrite fault("case_000002.vtu");
    run = perifrac({"run", input, "-o", failed.string()}, dir);
  }
  expect_failed_summary(failed, run, "frames/case_000002.vtu");
  EXPECT_EQ(read_json(failed / "summary.json").value("frames", -1L), 2) << "frames on disk";
  EXPECT_FALSE(fs::exists(failed / "frames" / "case_000002.vtu"));

  run_with(dir, {"run", input, "-o", clean.string()}, {}, 0);
  for (const char* frame : {"case_000000.vtu", "case_000001.vtu"})
    EXPECT_EQ(slurp(failed / "frames" / frame), slurp(clean / "frames" / frame)) << frame;
  // The .pvd lists the two frames written, and is whole.
  const std::string pvd = slurp(failed / "case.pvd");
  EXPECT_TRUE(contains(pvd, "frames/case_000001.vtu") && !contains(pvd, "case_000002")) << pvd;
  EXPECT_TRUE(pvd.ends_with("</VTKFile>\n")) << pvd;
}

// A restart rewrites series.csv with the checkpoint's rows first: that write fails, and the
// completed run's series.csv stays as it was; the checkpoint still continues.
TEST(WriteFault, FailedSeriesWriteExitsOneAndKeepsTheEarlierSeries) {
  TempDir dir;
  write(dir / "case.yaml", kTinyCase);
  const std::string input = (dir / "case.yaml").string();
  const fs::path out = dir / "out", straight = dir / "straight";
  run_with(dir, {"run", input, "-o", out.string()}, {"output.checkpoint_every=20"}, 0);
  const std::string series = slurp(out / "series.csv");
  Result run;
  {
    const FailWrite fault("series.csv");
    run = perifrac({"run", "--restart", out.string(), "--set", "time.steps=40"}, dir);
  }
  expect_failed_summary(out, run, "series.csv");
  EXPECT_EQ(slurp(out / "series.csv"), series);

  run_with(dir, {"run", "--restart", out.string()}, {"time.steps=40"}, 0);
  run_with(dir, {"run", input, "-o", straight.string()}, {"time.steps=40"}, 0);
  EXPECT_EQ(hash_in(out), hash_in(straight));
  EXPECT_EQ(slurp(out / "series.csv"), slurp(straight / "series.csv"));
}

// The checkpoint of step 10, then a restart whose checkpoint at step 20 fails: step 10's
// stays, byte for byte, and restarts to the state_hash of 20 straight steps.
TEST(WriteFault, FailedCheckpointWriteExitsOneAndKeepsTheEarlierCheckpoint) {
  TempDir dir;
  write(dir / "case.yaml", kTinyCase);
  const std::string input = (dir / "case.yaml").string();
  const fs::path out = dir / "out", straight = dir / "straight";
  run_with(dir, {"run", input, "-o", out.string()}, {"time.steps=10", "output.checkpoint_every=10"}, 0);
  const std::string checkpoint = slurp(out / "checkpoint.h5");
  Result run;
  {
    const FailWrite fault("checkpoint.h5");
    run = perifrac({"run", "--restart", out.string(), "--set", "time.steps=20"}, dir);
  }
  expect_failed_summary(out, run, (out / "checkpoint.h5").string());
  EXPECT_EQ(slurp(out / "checkpoint.h5"), checkpoint);

  run_with(dir, {"run", "--restart", out.string()}, {"time.steps=20"}, 0);
  EXPECT_EQ(read_json(out / "summary.json").value("restarted_from_step", -1L), 10);
  run_with(dir, {"run", input, "-o", straight.string()}, {}, 0);
  EXPECT_EQ(hash_in(out), hash_in(straight));
}

}  // namespace
}  // namespace perifrac
