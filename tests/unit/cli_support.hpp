#pragma once
// The `perifrac` command run as a user runs it, for the CLI tests (test_cli*.cpp): the real
// executable (PERIFRAC_BINARY) through the shell, stdout and stderr captured to files, in a
// fresh folder per test.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace perifrac::cli {

namespace fs = std::filesystem;

// Single-quoted for /bin/sh, so that any path survives the shell.
inline std::string quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Result {
  int code = -1;
  std::string out, err;
};

// A fresh folder per test, removed afterwards; the name holds the pid so that
// parallel ctest processes never share one.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    path_ = fs::temp_directory_path() / ("perifrac_cli_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

// Runs `perifrac ARGS --threads N`, by default one (one thread: ctest runs tests side by side, and
// OpenMP spin-waits badly when the cores are oversubscribed).
inline Result perifrac(const std::vector<std::string>& args, const TempDir& dir, int threads = 1) {
  std::string command = quote(PERIFRAC_BINARY);
  for (const std::string& a : args) command += " " + quote(a);
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  command += " --threads " + std::to_string(threads) + " >" + quote(out.string()) + " 2>" + quote(err.string());
  const int status = std::system(command.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

inline nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

inline void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// A small valid case: 100 points, a pre-strain so that something moves.
inline const char* kTinyCase = R"(dimension: 2
discretization: {spacing: 0.001}
materials:
  m: {density: 1000, youngs_modulus: 1e9, poisson_ratio: 0.25}
bodies:
  - name: square
    material: m
    region: {box: {min: [0, 0], max: [0.01, 0.01]}}
    initial_displacement_gradient: [[1e-4, 0], [0, 0]]
boundary_conditions:
  - {name: left, region: {box: {min: [0, 0], max: [0.001, 0.01]}}, fixed: [x, y]}
time: {steps: 20}
output: {frame_every: 10}
)";

inline std::vector<fs::path> files_in(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().extension() == extension) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace perifrac::cli
