// `perifrac run` with time.solver static: the residual criterion as the user sees it
// (series.csv, summary.json, exit codes 0 and 4), the aperture CSV, and a pressure face
// that misses the body.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace perifrac {
namespace {

namespace fs = std::filesystem;

struct CliResult {
  int code = -1;
  std::string err;
};

class StaticCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("perifrac_static_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  CliResult perifrac(const std::string& case_text, const std::vector<std::string>& sets = {}) {
    std::ofstream(dir_ / "case.yaml") << case_text;
    std::string command = std::string("'") + PERIFRAC_BINARY + "' run '" + (dir_ / "case.yaml").string() +
                          "' -o '" + (dir_ / "out").string() + "' --threads 1";
    for (const std::string& s : sets) command += " --set '" + s + "'";
    command += " 2>'" + (dir_ / "stderr.txt").string() + "'";
    const int status = std::system(command.c_str());
    CliResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(dir_ / "stderr.txt");
    std::stringstream text;
    text << in.rdbuf();
    r.err = text.str();
    return r;
  }
  nlohmann::json summary() const {
    std::ifstream in(dir_ / "out/summary.json");
    return nlohmann::json::parse(in);
  }
  // One column of series.csv.
  std::vector<double> column(const std::string& name) const {
    std::ifstream in(dir_ / "out/series.csv");
    std::string line, cell;
    std::getline(in, line);
    std::stringstream header(line);
    int index = -1;
    for (int k = 0; std::getline(header, cell, ','); ++k)
      if (cell == name) index = k;
    std::vector<double> out;
    while (index >= 0 && std::getline(in, line)) {
      std::stringstream row(line);
      for (int k = 0; std::getline(row, cell, ','); ++k)
        if (k == index) out.push_back(std::stod(cell));
    }
    return out;
  }
  fs::path dir_;
};

// A plate 1 m x 0.5 m (dx 0.1 m) on symmetry planes x = 0 and y = 0, pressed by 1 MPa on
// its top face.
const char* kPressedPlate = R"(dimension: 2
discretization: {spacing: 0.1}
materials:
  rock: {density: 2500, youngs_modulus: 10e9, poisson_ratio: 0.2}
bodies:
  - {name: plate, material: rock, region: {box: {min: [0, 0], max: [1, 0.5]}}}
symmetry_planes:
  - {axis: x, position: 0}
  - {axis: y, position: 0}
boundary_conditions:
  - name: top
    pressure: {value: 1e6, face: [[0, 0.5], [1, 0.5]], normal: [0, -1]}
apertures:
  - {name: top, face: [[0, 0.5], [1, 0.5]], normal: [0, -1], samples: 4}
time: {solver: static, tolerance: 1e-5}
output: {series_every: 1}
)";

TEST_F(StaticCli, StopsAtTheFirstIterateBelowTheTolerance) {
  const CliResult r = perifrac(kPressedPlate);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("converged at iteration"), std::string::npos) << r.err;
  const nlohmann::json s = summary();
  EXPECT_EQ(s.value("status", ""), "completed");
  EXPECT_EQ(s.value("solver", ""), "static");
  EXPECT_TRUE(s.value("converged", false));
  const std::vector<double> residual = column("residual"), step = column("step");
  ASSERT_GE(residual.size(), 3u);
  EXPECT_LE(residual.back(), 1e-5);
  for (std::size_t k = 0; k + 1 < residual.size(); ++k) EXPECT_GT(residual[k], 1e-5) << "row " << k;
  EXPECT_EQ(s.value("iterations", 0L), static_cast<long>(step.back()));
  EXPECT_DOUBLE_EQ(s.value("residual", 1.0), residual.back());
  // The aperture file: 4 samples; the top face moves down (compression), "opening" < 0.
  std::ifstream in(dir_ / "out/aperture_top.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "step,time,s,x,y,opening,u_plus,u_minus");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 4);
}

TEST_F(StaticCli, ReportsNonConvergenceWithExitCodeFour) {
  const CliResult r = perifrac(kPressedPlate, {"time.max_iterations=5"});
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("NOT converged"), std::string::npos) << r.err;
  const nlohmann::json s = summary();
  EXPECT_EQ(s.value("status", ""), "not_converged");
  EXPECT_FALSE(s.value("converged", true));
  EXPECT_EQ(s.value("iterations", 0L), 5);
  EXPECT_GT(s.value("residual", 0.0), 1e-5);
}

TEST_F(StaticCli, PressureFaceOutsideTheBodyIsBadInput) {
  const CliResult r = perifrac(kPressedPlate, {"boundary_conditions.0.pressure={value: 1e6, face: [[0, 2], [1, 2]], normal: [0, 1]}"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("boundary_conditions.0.pressure"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
}  // namespace perifrac
