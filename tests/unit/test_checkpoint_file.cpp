// The checkpoint file on its own (io/checkpoint_file.hpp): every element type read back
// as written, the atomic commit (an unfinished writer leaves the previous file and no
// temporary), and a missing, truncated or foreign file as an InputError naming it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "perifrac/core/error.hpp"
#include "perifrac/io/checkpoint_file.hpp"

namespace perifrac {
namespace {

namespace fs = std::filesystem;

class CheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("perifrac_checkpoint_file_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path() const { return (dir_ / "checkpoint.h5").string(); }
  std::vector<fs::path> files() const {
    std::vector<fs::path> out;
    for (const auto& entry : fs::directory_iterator(dir_)) out.push_back(entry.path().filename());
    return out;
  }
  fs::path dir_;
};

// The message of the InputError `body` throws ("" if none).
template <typename Body>
std::string input_error_of(Body&& body) {
  try {
    body();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST_F(CheckpointFile, EveryTypeReadsBackAsWritten) {
  const std::vector<double> doubles = {1.5, -0.0, 1e-300, 3.0, 4.0, 5.0};
  const std::vector<float> floats = {0.25f, -7.0f};
  const std::vector<std::int64_t> longs = {-1, 9007199254740993LL};
  const std::vector<std::int32_t> ints = {-3, 2147483647};
  const std::vector<std::uint8_t> bytes = {0, 1, 255};
  {
    CheckpointWriter file(path());
    file.write("a/b/doubles", doubles.data(), 3, 2);  // 3 rows of 2: intermediate groups made
    file.write("floats", floats);
    file.write("a/longs", longs);
    file.write("ints", ints);
    file.write("bytes", bytes);
    file.write("empty", std::vector<double>{});
    file.write_scalar("a/scalar", 2.5);
    file.write_text("text", "line one\nline: two\n");
    file.write_text("empty_text", "");
    EXPECT_GT(file.commit(), 0u);
  }
  EXPECT_EQ(files(), std::vector<fs::path>{"checkpoint.h5"});
  const CheckpointReader file(path());
  EXPECT_EQ(file.read<double>("a/b/doubles", 2), doubles);
  EXPECT_EQ(std::signbit(file.read<double>("a/b/doubles", 2)[1]), true);  // -0.0 stays -0.0
  EXPECT_EQ(file.read<float>("floats"), floats);
  EXPECT_EQ(file.read<std::int64_t>("a/longs"), longs);
  EXPECT_EQ(file.read<std::int32_t>("ints"), ints);
  EXPECT_EQ(file.read<std::uint8_t>("bytes"), bytes);
  EXPECT_TRUE(file.read<double>("empty").empty());
  EXPECT_EQ(file.read_scalar<double>("a/scalar"), 2.5);
  EXPECT_EQ(file.read_text("text"), "line one\nline: two\n");
  EXPECT_EQ(file.read_text("empty_text"), "");
  EXPECT_TRUE(file.has("a/b/doubles"));
  EXPECT_FALSE(file.has("a/b/missing"));
  EXPECT_FALSE(file.has("nowhere/at/all"));
}

// write_rows (the parallel writer's way, here on one rank): runs of rows given out of
// order land at their file rows, rows no run covers read 0, multi-column rows stay whole.
TEST_F(CheckpointFile, RowRunsLandAtTheirFileRows) {
  // Local rows 0..4 of 2 columns: local row r holds (10 r, 10 r + 1).
  std::vector<double> local;
  for (int r = 0; r < 5; ++r) {
    local.push_back(10.0 * r);
    local.push_back(10.0 * r + 1);
  }
  const std::vector<std::uint8_t> flags = {1, 2, 3, 4, 5};
  {
    CheckpointWriter writer(path());
    // File rows: 6 <- local 3, 0..1 <- local 0..1, 7 <- local 4, 2 <- local 2 (runs 0..2 merge).
    std::vector<CheckpointRowRun> runs = {{6, 3, 1}, {0, 0, 2}, {7, 4, 1}, {2, 2, 1}};
    writer.write_rows("a/pairs", local.data(), runs, 9, 2);
    writer.write_rows("a/flags", flags.data(), runs, 9);
    writer.write_rows("a/none", flags.data(), {}, 3);
    writer.commit();
  }
  const CheckpointReader reader(path());
  const std::vector<double> pairs = reader.read<double>("a/pairs", 2);
  const std::vector<double> expected = {0, 1, 10, 11, 20, 21, 0, 0, 0, 0, 0, 0, 30, 31, 40, 41, 0, 0};
  EXPECT_EQ(pairs, expected);
  EXPECT_EQ(reader.read<std::uint8_t>("a/flags"), (std::vector<std::uint8_t>{1, 2, 3, 0, 0, 0, 4, 5, 0}));
  EXPECT_EQ(reader.read<std::uint8_t>("a/none"), (std::vector<std::uint8_t>{0, 0, 0}));
  EXPECT_EQ(reader.rows("a/pairs", 2), 9u);

  // And back by runs (a restart's share): file rows 7, 0..2 and 6 into local rows 0, 2..4
  // and 5 of 6 (local row 1 named by no run stays 0).
  const std::vector<double> share = reader.read_rows<double>("a/pairs", {{0, 2, 3}, {7, 0, 1}, {6, 5, 1}}, 6, 2);
  const std::vector<double> expected_share = {40, 41, 0, 0, 0, 1, 10, 11, 20, 21, 30, 31};
  EXPECT_EQ(share, expected_share);
  EXPECT_THROW(reader.read_rows<std::uint8_t>("a/flags", {{8, 0, 2}}, 2), InputError);  // past row 8
}

TEST_F(CheckpointFile, MissingOrMisshapenDatasetIsAnInputErrorNamingFileAndDataset) {
  {
    CheckpointWriter file(path());
    file.write("pairs", std::vector<double>{1, 2, 3, 4}.data(), 2, 2);
    file.commit();
  }
  const CheckpointReader file(path());
  const std::string missing = input_error_of([&] { file.read<double>("solid/points/velocity", 2); });
  EXPECT_NE(missing.find(path()), std::string::npos) << missing;
  EXPECT_NE(missing.find("solid/points/velocity"), std::string::npos) << missing;
  const std::string shape = input_error_of([&] { file.read<double>("pairs", 3); });
  EXPECT_NE(shape.find("columns"), std::string::npos) << shape;
  EXPECT_NE(input_error_of([&] { file.read_scalar<double>("pairs"); }), "");
}

TEST_F(CheckpointFile, UnfinishedWriterKeepsThePreviousFileAndLeavesNoTemporary) {
  {
    CheckpointWriter file(path());
    file.write_scalar<std::int64_t>("step", 10);
    file.commit();
  }
  try {
    CheckpointWriter file(path());
    file.write_scalar<std::int64_t>("step", 20);
    throw std::runtime_error("the write failed on the way");  // no commit()
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(files(), std::vector<fs::path>{"checkpoint.h5"});
  EXPECT_EQ(CheckpointReader(path()).read_scalar<std::int64_t>("step"), 10);
}

TEST_F(CheckpointFile, TruncatedMissingOrForeignFileIsAnInputErrorNamingIt) {
  {
    CheckpointWriter file(path());
    file.write("values", std::vector<double>(10000, 1.0));
    file.commit();
  }
  const auto size = fs::file_size(path());
  for (const std::uintmax_t keep : {size / 2, std::uintmax_t{100}, std::uintmax_t{0}}) {
    fs::resize_file(path(), keep);
    const std::string message = input_error_of([&] { CheckpointReader file(path()); });
    EXPECT_EQ(message.rfind(path() + ": error: ", 0), 0u) << "kept " << keep << " bytes: " << message;
  }
  std::ofstream(path()) << "dimension: 2\n";  // a case file where the checkpoint should be
  EXPECT_NE(input_error_of([&] { CheckpointReader file(path()); }).find("not an HDF5 file"),
            std::string::npos);
  fs::remove(path());
  EXPECT_NE(input_error_of([&] { CheckpointReader file(path()); }).find("no checkpoint"), std::string::npos);
}

}  // namespace
}  // namespace perifrac
