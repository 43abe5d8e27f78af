// The parameter table (io/parameter_table.hpp) against docs/case-file.md's key tables,
// the schema of allowed keys and `perifrac keys`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"
#include "perifrac/io/parameter_table.hpp"

namespace perifrac {
namespace {

namespace fs = std::filesystem;

std::string trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t");
  const std::size_t b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::string without_backticks(std::string s) {
  std::erase(s, '`');
  return trim(s);
}

// The cells of a Markdown table row; \| stays inside its cell.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      out.push_back(trim(cell));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return out;
}

struct DocRow {
  std::string heading, key, default_text;
  int line = 0;
};

// Every row of every `| key | type | default | rule |` table, under the heading above it;
// a key cell may name several keys ("`C_l`, `C_q`").
std::vector<DocRow> documented_keys() {
  std::ifstream in(fs::path(PERIFRAC_SOURCE_DIR) / "docs/case-file.md");
  std::vector<DocRow> rows;
  std::string line, heading;
  bool in_table = false;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.rfind("#", 0) == 0) heading = trim(line.substr(line.find(' ') + 1));
    if (line.rfind("| key | type | default | rule |", 0) == 0) {
      in_table = true;
      continue;
    }
    if (line.rfind("|", 0) != 0) {
      in_table = false;
      continue;
    }
    if (!in_table || line.rfind("|---", 0) == 0) continue;
    const std::vector<std::string> row = cells(line);
    if (row.size() < 3) continue;
    std::stringstream keys(row[0]);
    for (std::string key; std::getline(keys, key, ',');)
      rows.push_back({heading, without_backticks(key), without_backticks(row[2]), number});
  }
  return rows;
}

TEST(ParameterTable, EveryKeyIsDocumentedWithItsDefault) {
  const std::vector<DocRow> docs = documented_keys();
  ASSERT_FALSE(docs.empty()) << "no key tables found in docs/case-file.md";
  for (const ParamInfo& p : parameter_list()) {
    SCOPED_TRACE(p.path);
    const auto it = std::find_if(docs.begin(), docs.end(), [&](const DocRow& d) {
      return d.heading == p.section && d.key == p.key;
    });
    if (it == docs.end()) {  // report every missing key, not just the first
      ADD_FAILURE() << "docs/case-file.md has no row for `" << p.key << "` in the key table of \""
                    << p.section << "\" (perifrac keys --markdown prints one)";
      continue;
    }
    EXPECT_EQ(it->default_text, p.default_text)
        << "docs/case-file.md:" << it->line << ": the default of `" << p.key << "` differs";
  }
}

TEST(ParameterTable, EveryDocumentedKeyExists) {
  for (const DocRow& d : documented_keys()) {
    SCOPED_TRACE("docs/case-file.md:" + std::to_string(d.line));
    bool found = false;
    for (const ParamInfo& p : parameter_list()) {
      // The top level's table also lists the sections (`time`, `fluids`, ...).
      const bool section = d.heading == "Top level" && p.path.rfind(d.key + ".", 0) == 0;
      found = found || (p.section == d.heading && p.key == d.key) || section;
    }
    EXPECT_TRUE(found) << "`" << d.key << "` under \"" << d.heading
                       << "\" is not in the parameter table";
  }
}

TEST(ParameterTable, PathsAreUniqueAndRowsComplete) {
  std::set<std::string> paths;
  for (const ParamInfo& p : parameter_list()) {
    EXPECT_TRUE(paths.insert(p.path).second) << "twice: " << p.path;
    EXPECT_FALSE(p.doc.empty()) << p.path;
    EXPECT_FALSE(p.default_text.empty()) << p.path;
    EXPECT_EQ(p.type == ParamType::choice, !p.choices.empty()) << p.path;
  }
}

// Every key of the table is a key --set accepts (the schema is built from the table), and
// an unknown one is not: list indices and names stand in for N and NAME.
TEST(ParameterTable, EveryKeyIsAllowedBySet) {
  const std::string base =
      "dimension: 3\ndiscretization: {spacing: 1}\n"
      "materials: {m: {density: 1, youngs_modulus: 1, poisson_ratio: 0}}\n"
      "bodies: [{material: m, region: {box: {min: [0, 0, 0], max: [1, 1, 1]}}}]\n"
      "time: {steps: 0}\n";
  for (const ParamInfo& p : parameter_list()) {
    if (p.path.rfind("REGION.", 0) == 0) continue;  // below any region key: bodies.N.region
    std::string path = p.path;
    for (const auto& [from, to] : {std::pair{".N.", ".0."}, std::pair{".NAME", ".m"}})
      for (std::size_t at; (at = path.find(from)) != std::string::npos;)
        path.replace(at, std::string(from).size(), to);
    if (path.size() > 2 && path.substr(path.size() - 2) == ".N") path.replace(path.size() - 2, 2, ".0");
    SCOPED_TRACE(path);
    try {
      read_case_text(base, "k.yaml", {path + "=1"});
    } catch (const InputError& e) {
      // A value may be wrong for the key (1 is no region); the path must not be.
      const std::string what = e.what();
      for (const char* path_error : {"unknown key", "unknown component", "unknown region type",
                                     "unknown precrack type", "has no key", "is a list"})
        EXPECT_EQ(what.find(path_error), std::string::npos) << what;
    }
  }
  try {
    read_case_text(base, "k.yaml", {"time.stepz=1"});
    ADD_FAILURE() << "time.stepz accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'stepz'"), std::string::npos) << e.what();
  }
}

std::string run_keys(const std::string& args) {
  const std::string command = std::string(PERIFRAC_BINARY) + " keys " + args;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buffer{};
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) > 0;)
    out.append(buffer.data(), n);
  return out;
}

TEST(ParameterTable, KeysJsonListsEveryKey) {
  const nlohmann::json keys = nlohmann::json::parse(run_keys("--json"));
  ASSERT_EQ(keys.size(), parameter_list().size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const ParamInfo& p = parameter_list()[i];
    EXPECT_EQ(keys[i]["path"], p.path);
    EXPECT_EQ(keys[i]["default"], p.default_text);
    EXPECT_EQ(keys[i]["doc"], p.doc);
  }
  const nlohmann::json& fluid = *std::find_if(keys.begin(), keys.end(), [](const auto& k) {
    return k["path"] == "fluids.N.density_diffusion";
  });
  EXPECT_EQ(fluid["default"], "0");
  EXPECT_EQ(fluid["bounds"], ">= 0");
}

TEST(ParameterTable, KeysTextAndMarkdown) {
  const std::string text = run_keys("");
  EXPECT_NE(text.find("discretization.horizon"), std::string::npos);
  EXPECT_NE(text.find("3 × spacing"), std::string::npos);
  EXPECT_EQ(run_keys("--markdown"), parameters_markdown());
}

}  // namespace
}  // namespace perifrac
