// Irregular discretisations (issue 18, part 5): bodies from a CSV point file and jittered
// lattice bodies. A lattice body written as a point file reads back as the same body; the
// jitter is a function of its seed; neither kind has lattice cells (partial volumes, wall
// samples); bad point files fail at their file and line (tests/bad_input_points).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>

#include "cli_support.hpp"
#include "perifrac/app/simulation.hpp"
#include "perifrac/coupling/wall_sampling.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

using cli::TempDir;

// A plate held at one end and pulled at the other; `body` is its body's flow map.
std::string plate_case(const std::string& body, const std::string& materials = "") {
  return R"(dimension: 2
thickness: 0.01
discretization: {spacing: 0.01, partial_volumes: false}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25})" + materials + R"(}
bodies: [{name: plate, material: m, )" + body + R"(}]
boundary_conditions:
  - {region: {box: {min: [0, 0], max: [0.01, 0.06]}}, fixed: [x, y]}
  - {region: {box: {min: [0.19, 0], max: [0.2, 0.06]}}, velocity: {x: 0.01}}
time: {steps: 40}
)";
}

const char* kPlateRegion = "region: {box: {min: [0, 0], max: [0.2, 0.06]}}";

// The owned points as a point file, in the shortest text that reads back to the same doubles.
void write_csv(const std::filesystem::path& path, const PointStore<2>& p,
               const std::vector<std::string>& material = {}) {
  std::ofstream out(path);
  out << "# written by test_point_bodies\n" << (material.empty() ? "x,y,volume\n" : "x, y, volume, material\n");
  for (std::size_t i = 0; i < p.owned; ++i) {
    out << fmt::format("{},{},{}", p.reference[i][0], p.reference[i][1], p.volume[i]);
    if (!material.empty()) out << "," << material[i];
    out << "\n";
  }
}

void run_steps(Simulation<2>& sim) {
  sim.initialise();
  for (long s = 0; s < sim.total_steps(); ++s) sim.step();
}

TEST(PointBodies, LatticeBodyReadsBackFromItsPoints) {
  TempDir dir;
  Simulation<2> lattice(read_case_text(plate_case(kPlateRegion), (dir / "lattice.yaml").string()));
  write_csv(dir / "plate.csv", lattice.points());
  const CaseSpec spec = read_case_text(plate_case("points: plate.csv"), (dir / "points.yaml").string());
  ASSERT_TRUE(spec.bodies[0].points);
  EXPECT_NEAR(*spec.bodies[0].spacing, 0.01, 1e-15);  // from the mean volume dx^2 x thickness
  Simulation<2> points(spec);
  EXPECT_TRUE(points.lattice_plan().bodies[0].irregular);
  EXPECT_FALSE(lattice.lattice_plan().bodies[0].irregular);

  const PointStore<2>& a = lattice.points();
  const PointStore<2>& b = points.points();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(lattice.bond_pairs(), points.bond_pairs());
  EXPECT_EQ(lattice.dt(), points.dt());
  for (std::size_t i = 0; i < a.size(); ++i) {  // the file's order is the sorted one: kept
    ASSERT_EQ(a.reference[i], b.reference[i]) << i;
    ASSERT_EQ(a.volume[i], b.volume[i]) << i;
    ASSERT_EQ(a.flags[i], b.flags[i]) << i;
  }
  run_steps(lattice);
  run_steps(points);
  double moved = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.position[i], b.position[i]) << i;
    ASSERT_EQ(a.velocity[i], b.velocity[i]) << i;
    moved = std::max(moved, (a.position[i] - a.reference[i]).norm());
  }
  EXPECT_GT(moved, 0);  // the steps did something
  // The resolved case names the file by its absolute path and reads back the same points.
  const CaseSpec back = read_case_text(resolved_case_yaml(spec), (dir / "elsewhere.yaml").string());
  ASSERT_TRUE(back.bodies[0].points);
  EXPECT_EQ(back.bodies[0].points->position, spec.bodies[0].points->position);
  EXPECT_EQ(back.bodies[0].spacing, spec.bodies[0].spacing);
}

// 3D: the columns in another order; the spacing is cbrt of the mean volume.
TEST(PointBodies, ThreeDimensionalPointFile) {
  TempDir dir;
  const std::string lattice_case = R"(dimension: 3
discretization: {spacing: 0.02, partial_volumes: false}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies: [{material: m, region: {box: {min: [0, 0, 0], max: [0.2, 0.12, 0.1]}}}]
time: {steps: 1}
)";
  Simulation<3> lattice(read_case_text(lattice_case, (dir / "lattice.yaml").string()));
  const PointStore<3>& a = lattice.points();
  {
    std::ofstream out(dir / "block.csv");
    out << "volume,z,x,y\n";
    for (std::size_t i = 0; i < a.owned; ++i)
      out << fmt::format("{},{},{},{}\n", a.volume[i], a.reference[i][2], a.reference[i][0], a.reference[i][1]);
  }
  std::string text = lattice_case;
  text.replace(text.find("region: {box: {min: [0, 0, 0], max: [0.2, 0.12, 0.1]}}"),
               std::string("region: {box: {min: [0, 0, 0], max: [0.2, 0.12, 0.1]}}").size(), "points: block.csv");
  const CaseSpec spec = read_case_text(text, (dir / "points.yaml").string());
  EXPECT_EQ(*spec.bodies[0].spacing, std::cbrt(a.volume[0]));
  EXPECT_NEAR(*spec.bodies[0].spacing, 0.02, 1e-15);
  Simulation<3> points(spec);
  ASSERT_EQ(points.points().size(), a.size());
  EXPECT_EQ(points.bond_pairs(), lattice.bond_pairs());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(points.points().reference[i], a.reference[i]) << i;
}

// A material column overrides the body's material point by point, each at the body's horizon.
TEST(PointBodies, MaterialColumnPerPoint) {
  TempDir dir;
  Simulation<2> lattice(read_case_text(plate_case(kPlateRegion), (dir / "lattice.yaml").string()));
  const PointStore<2>& a = lattice.points();
  std::vector<std::string> material(a.owned);
  for (std::size_t i = 0; i < a.owned; ++i) material[i] = a.reference[i][0] > 0.1 ? "heavy" : "";
  write_csv(dir / "plate.csv", a, material);
  const CaseSpec spec = read_case_text(
      plate_case("points: plate.csv, spacing: 0.01",
                 ", heavy: {density: 3000, youngs_modulus: 2e6, poisson_ratio: 0.25}"),
      (dir / "points.yaml").string());
  Simulation<2> sim(spec);
  const PointStore<2>& p = sim.points();
  for (std::size_t i = 0; i < p.owned; ++i)
    EXPECT_EQ(p.density[i], p.reference[i][0] > 0.1 ? 3000 : 1000) << i;
}

std::vector<Vec<2>> jittered(double amplitude, long seed, std::vector<double>* volumes = nullptr) {
  const std::string body = fmt::format("{}, jitter: {{amplitude: {}, seed: {}}}", kPlateRegion,
                                       amplitude, seed);
  Simulation<2> sim(read_case_text(plate_case(body), "jitter.yaml"));
  const PointStore<2>& p = sim.points();
  std::vector<Vec<2>> by_fill_order(p.owned);  // the global id is the fill order
  for (std::size_t i = 0; i < p.owned; ++i) by_fill_order[static_cast<std::size_t>(p.global_id[i])] = p.reference[i];
  if (volumes) volumes->assign(p.volume.begin(), p.volume.begin() + static_cast<long>(p.owned));
  return by_fill_order;
}

TEST(PointBodies, JitterIsAFunctionOfItsSeed) {
  const std::vector<Vec<2>> lattice = jittered(0, 0);
  std::vector<double> volumes;
  const std::vector<Vec<2>> a = jittered(0.25, 7, &volumes);
  EXPECT_EQ(a, jittered(0.25, 7));
  const std::vector<Vec<2>> b = jittered(0.25, 8);
  ASSERT_EQ(a.size(), lattice.size());
  ASSERT_EQ(b.size(), lattice.size());
  long same = 0;
  double largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same += a[i] == b[i];
    largest = std::max(largest, (a[i] - lattice[i]).cwiseAbs().maxCoeff());
  }
  EXPECT_EQ(same, 0);
  EXPECT_LE(largest, 0.25 * 0.01);
  EXPECT_GT(largest, 0.2 * 0.01);  // the offsets fill their range
  for (double v : volumes) EXPECT_EQ(v, 0.01 * 0.01 * 0.01);  // dx^2 x thickness, unchanged
}

// Irregular bodies: no partial volumes (whatever the case asks) and no wall samples.
TEST(PointBodies, IrregularBodiesHaveNoCells) {
  const std::string text = R"(dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e5, poisson_ratio: 0.25}}
bodies:
  - {name: block, material: m, region: {box: {min: [0.1, 0], max: [0.16, 0.1]}}, spacing: 0.005,
     jitter: {amplitude: 0.1, seed: 3}}
fluids:
  - {name: water, region: {box: {min: [0, 0], max: [0.1, 0.1]}}, rho0: 1000, sound_speed: 10}
coupling: {wall_sampling: fluid_lattice}
time: {steps: 1}
)";
  Simulation<2> sim(read_case_text(text, "walls.yaml"));
  const LatticePlan& plan = sim.lattice_plan();
  ASSERT_TRUE(plan.bodies[0].irregular);
  EXPECT_FALSE(plan.bond_options(true)[0].partial_volumes);
  const LatticeFrame fluid{0.01, 0, Vec3::Zero()};
  const std::vector<RegionPtr> regions = {sim.spec().bodies[0].region};
  const WallSamples<2> walls = sample_walls<2>(sim.points(), plan.bodies, regions, fluid, 1.0,
                                                      WallResampling::region);
  EXPECT_FALSE(walls.resampled);
  EXPECT_EQ(walls.size(), sim.points().size());
}

// ---- tests/bad_input_points: each case's first line is "# expect: FILE LINE KEY", FILE
// the file the error names (a CSV next to it), LINE its line. ----

struct BadPoints {
  std::filesystem::path path;
  std::string file, key;
  int line = 0;
};

std::vector<BadPoints> bad_point_cases() {
  namespace fs = std::filesystem;
  std::vector<BadPoints> out;
  for (const auto& entry : fs::directory_iterator(fs::path(PERIFRAC_SOURCE_DIR) / "tests/bad_input_points")) {
    if (entry.path().extension() != ".yaml") continue;
    BadPoints bad;
    bad.path = entry.path();
    std::ifstream in(entry.path());
    std::string hash, tag;
    in >> hash >> tag >> bad.file >> bad.line >> bad.key;
    if (hash != "#" || tag != "expect:") bad.line = 0;
    out.push_back(bad);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  return out;
}

TEST(PointBodies, BadPointFilesFailAtTheirLine) {
  const std::vector<BadPoints> cases = bad_point_cases();
  EXPECT_GE(cases.size(), 6u);
  for (const BadPoints& bad : cases) {
    SCOPED_TRACE(bad.path.string());
    ASSERT_GT(bad.line, 0) << "first line must be '# expect: FILE LINE KEY'";
    try {
      read_case(bad.path.string());
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      const std::string expected_file = (bad.path.parent_path() / bad.file).string();
      EXPECT_EQ(e.file(), expected_file) << e.what();
      EXPECT_EQ(e.line(), bad.line) << e.what();
      EXPECT_GT(e.column(), 0) << e.what();
      EXPECT_NE(e.key().find(bad.key), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(expected_file + ":" + std::to_string(bad.line) + ":", 0), 0u)
          << e.what();
    }
  }
}

// Through the command: an input error, exit code 2, the CSV's place in the message.
TEST(PointBodies, BadPointFileExitsWithInputError) {
  TempDir dir;
  const BadPoints bad = bad_point_cases().front();
  const cli::Result r = cli::perifrac({"check", bad.path.string()}, dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(bad.file + ":" + std::to_string(bad.line) + ":"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace perifrac
