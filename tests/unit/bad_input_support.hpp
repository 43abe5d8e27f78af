#pragma once
// The bad-input fixtures, for the reader's tests (test_case_reader.cpp) and the command's
// (test_cli.cpp): tests/bad_input, cases the reader rejects; tests/bad_input_setup, cases
// the reader accepts and the fluid's set-up rejects (the inflow); tests/bad_input_run, cases
// the reader accepts and the run rejects before its first step (step counts, output fields). The first line of every file is
// "# expect: LINE [KEY]": the error names that line of the file and, with KEY, a key that
// contains KEY (without, no key).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace perifrac::bad_input {

namespace fs = std::filesystem;

struct BadInput {
  fs::path path;
  int line = 0;     // 0: the first line is not "# expect: LINE [KEY]"
  std::string key;  // empty: the error names no key
  bool setup = false;  // from tests/bad_input_setup or tests/bad_input_run
};

// gtest prints a parameter with this (instead of its bytes).
inline void PrintTo(const BadInput& bad, std::ostream* os) { *os << bad.path.string(); }

// Every entry of tests/`dir`, sorted, with its first line read. No entry is left out (no
// filter on the name): one the tests cannot use fails as a test of its own.
inline std::vector<BadInput> files(const std::string& dir) {
  std::vector<BadInput> out;
  for (const auto& entry : fs::directory_iterator(fs::path(PERIFRAC_SOURCE_DIR) / "tests" / dir)) {
    BadInput bad;
    bad.path = entry.path();
    bad.setup = dir != "bad_input";
    std::ifstream in(entry.path());
    std::string first, hash, tag;
    std::getline(in, first);
    std::istringstream header(first);
    if (header >> hash >> tag && hash == "#" && tag == "expect:" && header >> bad.line) header >> bad.key;
    else bad.line = 0;
    out.push_back(bad);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  return out;
}

// The number of entries of tests/`dir`, counted on their own.
inline int entries(const std::string& dir) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(PERIFRAC_SOURCE_DIR) / "tests" / dir)) {
    (void)entry;
    ++n;
  }
  return n;
}

// The number of tests registered in the suite `name` ("Prefix/Suite" for a parameterised
// one), run or filtered out: compared with entries(), it shows that every file is a test.
inline int tests_in_suite(const std::string& name) {
  const ::testing::UnitTest* unit = ::testing::UnitTest::GetInstance();
  for (int i = 0; i < unit->total_test_suite_count(); ++i)
    if (unit->GetTestSuite(i)->name() == name) return unit->GetTestSuite(i)->total_test_count();
  return 0;
}

// The test's name: the file's stem (setup cases prefixed "setup_"), alphanumerics and '_'.
inline std::string test_name(const BadInput& bad) {
  std::string name = (bad.setup ? "setup_" : "") + bad.path.stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

}  // namespace perifrac::bad_input
