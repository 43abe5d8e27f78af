// The case reader: every file in tests/bad_input must fail where its first line says.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bad_input_support.hpp"
#include "case_reader_support.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

using namespace case_test;
namespace fs = std::filesystem;

// ---- tests/bad_input: every file must fail where its first line says. ----

using bad_input::BadInput;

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

INSTANTIATE_TEST_SUITE_P(CaseReader, BadInputFile, testing::ValuesIn(bad_input::files("bad_input")),
                         [](const testing::TestParamInfo<BadInput>& param) {
                           return bad_input::test_name(param.param);
                         });

// Every file of tests/bad_input is a test above (not only some of them).
TEST(CaseReader, EveryBadInputIsChecked) {
  const int files = bad_input::entries("bad_input");
  EXPECT_GT(files, 0);
  EXPECT_EQ(bad_input::tests_in_suite("CaseReader/BadInputFile"), files);
}

}  // namespace
}  // namespace perifrac
