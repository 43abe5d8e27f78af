// `--max-memory SIZE` on `run` and `check` (issue 20, part 4): a case whose estimated peak
// memory (app/memory_estimate.hpp) exceeds SIZE is refused with exit 2, a message giving
// the estimate and the limit at the case's line, and nothing written. kTinyCase's estimate
// is about 0.2 MiB: 10K refuses it, 1M and more let it through.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace perifrac {
namespace {

using namespace cli;  // the helpers of cli_support.hpp
namespace fs = std::filesystem;

void expect_refused(const Result& r, const std::string& case_path, const std::string& limit) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.rfind(case_path + ":", 0), 0u) << "at the case's line: " << r.err;
  EXPECT_TRUE(contains(r.err, "would need about")) << "the estimate: " << r.err;
  EXPECT_TRUE(contains(r.err, "--max-memory limit of") && contains(r.err, limit)) << r.err;
}

TEST(MaxMemory, RunAboveTheLimitIsRefusedAndWritesNothing) {
  TempDir dir;
  write(dir / "case.yaml", kTinyCase);
  const std::string input = (dir / "case.yaml").string();
  const fs::path out = dir / "out";
  expect_refused(perifrac({"run", input, "-o", out.string(), "--max-memory", "10K"}, dir), input,
                 "(10240 bytes)");
  EXPECT_FALSE(fs::exists(out)) << "nothing written";
  expect_refused(perifrac({"run", input, "-o", out.string(), "--max-memory", "5000"}, dir), input,
                 "(5000 bytes)");
  EXPECT_FALSE(fs::exists(out));
  const Result fits = perifrac({"run", input, "-o", out.string(), "--max-memory", "2G"}, dir);
  EXPECT_EQ(fits.code, 0) << fits.err;
}

TEST(MaxMemory, CheckAboveTheLimitIsRefused) {
  TempDir dir;
  write(dir / "case.yaml", kTinyCase);
  const std::string input = (dir / "case.yaml").string();
  expect_refused(perifrac({"check", input, "--max-memory", "10K"}, dir), input, "(10240 bytes)");
  for (const char* fits : {"512M", "1M", "1048576", "2GiB"}) {
    const Result r = perifrac({"check", input, "--max-memory", fits}, dir);
    EXPECT_EQ(r.code, 0) << fits << ": " << r.err;
    EXPECT_TRUE(contains(r.out, "peak memory estimated")) << fits << ": " << r.out;
  }
}

TEST(MaxMemory, RestartAboveTheLimitIsRefused) {
  TempDir dir;
  write(dir / "case.yaml", kTinyCase);
  const fs::path out = dir / "out";
  const Result first = perifrac({"run", (dir / "case.yaml").string(), "-o", out.string(), "--set",
                                 "output.checkpoint_every=20"}, dir);
  ASSERT_EQ(first.code, 0) << first.err;
  const std::string summary = slurp(out / "summary.json");
  const Result r = perifrac({"run", "--restart", out.string(), "--set", "time.steps=40",
                             "--max-memory", "10K"}, dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--max-memory limit of")) << r.err;
  EXPECT_EQ(slurp(out / "summary.json"), summary) << "the run's files untouched";
}

TEST(MaxMemory, SizeThatIsNotASizeExitsTwo) {
  TempDir dir;
  write(dir / "case.yaml", kTinyCase);
  for (const char* bad : {"12X", "0", "-5", "1.5G", "two"}) {
    const Result r = perifrac({"check", (dir / "case.yaml").string(), "--max-memory", bad}, dir);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "--max-memory")) << bad << ": " << r.err;
  }
}

}  // namespace
}  // namespace perifrac
