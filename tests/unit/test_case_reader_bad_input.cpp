// The case reader: every file in tests/bad_input must fail where its first line says.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "case_reader_support.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

using namespace case_test;
namespace fs = std::filesystem;

// ---- tests/bad_input: every file must fail where its first line says. ----

struct BadInput {
  fs::path path;
  int line = 0;
  std::string key;  // empty: the error names no key
};

std::vector<BadInput> bad_inputs() {
  std::vector<BadInput> out;
  for (const auto& entry : fs::directory_iterator(fs::path(PERIFRAC_SOURCE_DIR) / "tests/bad_input")) {
    BadInput bad;
    bad.path = entry.path();
    std::ifstream in(entry.path());
    std::string first, tag;
    std::getline(in, first);
    std::istringstream header(first);
    header >> tag >> tag >> bad.line >> bad.key;  // "# expect: LINE [KEY]"
    out.push_back(bad);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  return out;
}

class BadInputFile : public testing::TestWithParam<BadInput> {};

TEST_P(BadInputFile, FailsAtTheExpectedLineAndKey) {
  const BadInput& bad = GetParam();
  ASSERT_GT(bad.line, 0) << bad.path << ": first line must be '# expect: LINE [KEY]'";
  try {
    read_case(bad.path.string());
    FAIL() << bad.path << " was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.line(), bad.line) << what;
    EXPECT_GT(e.column(), 0) << what;
    if (bad.key.empty())
      EXPECT_EQ(e.key(), "") << what;
    else
      EXPECT_NE(e.key().find(bad.key), std::string::npos) << what;
    const std::string prefix = bad.path.string() + ":" + std::to_string(bad.line) + ":";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(CaseReader, BadInputFile, testing::ValuesIn(bad_inputs()),
                         [](const testing::TestParamInfo<BadInput>& param) {
                           std::string name = param.param.path.stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(CaseReader, EnoughBadInputs) { EXPECT_GE(bad_inputs().size(), 15u); }

}  // namespace
}  // namespace perifrac
