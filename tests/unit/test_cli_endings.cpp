// How a run ends, as the user sees it: summary.json's state_hash.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_support.hpp"
#include "perifrac/app/state_hash.hpp"

namespace perifrac {
namespace {

using namespace cli;  // the helpers of cli_support.hpp
namespace fs = std::filesystem;

// A hydrostatic column in a rigid tank: fluid and solid state both enter the hash.
const char* kTankCase = R"(dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - {name: tank, material: m, rigid: true, region: {box: {min: [-0.03, -0.03], max: [0.13, 0]}}}
fluids:
  - {name: water, region: {box: {min: [0, 0], max: [0.1, 0.1]}}, rho0: 1000, sound_speed: 20}
gravity: [0, -10]
time: {steps: 10}
)";

std::string hash_of_run(const TempDir& dir, const std::string& case_name, const std::string& out,
                        int threads, const std::vector<std::string>& sets = {}) {
  std::vector<std::string> args = {"run", (dir / case_name).string(), "-o", (dir / out).string()};
  for (const std::string& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const Result r = perifrac(args, dir, threads);
  EXPECT_EQ(r.code, 0) << r.err;
  return read_json(dir / out / "summary.json").value("state_hash", std::string());
}

TEST(StateHash, Fnv1a64KnownValues) {
  // The published FNV-1a 64 test vectors: "" and "a".
  Fnv1a64 empty;
  EXPECT_EQ(empty.value(), 0xcbf29ce484222325ULL);
  Fnv1a64 a;
  const unsigned char byte = 'a';
  a.add_bytes(&byte, 1);
  EXPECT_EQ(a.value(), 0xaf63dc4c8601ec8cULL);
  // A double enters as its bit pattern: -0.0 and 0.0 are different states.
  Fnv1a64 plus, minus;
  plus.add(0.0);
  minus.add(-0.0);
  EXPECT_NE(plus.value(), minus.value());
}

TEST(StateHash, SameForAnyThreadCountDifferentForAnotherStep) {
  TempDir dir;
  write(dir / "tiny.yaml", kTinyCase);
  const std::string one = hash_of_run(dir, "tiny.yaml", "t1", 1);
  ASSERT_EQ(one.size(), 16u) << one;
  EXPECT_EQ(one.find_first_not_of("0123456789abcdef"), std::string::npos) << one;
  EXPECT_EQ(hash_of_run(dir, "tiny.yaml", "t2", 2), one);
  EXPECT_NE(hash_of_run(dir, "tiny.yaml", "t21", 1, {"time.steps=21"}), one);
}

TEST(StateHash, CoversTheFluid) {
  TempDir dir;
  write(dir / "tank.yaml", kTankCase);
  const std::string one = hash_of_run(dir, "tank.yaml", "t1", 1);
  EXPECT_EQ(hash_of_run(dir, "tank.yaml", "t2", 2), one);
  // The solid is rigid and does not move: only the fluid's state tells the steps apart.
  EXPECT_NE(hash_of_run(dir, "tank.yaml", "t11", 1, {"time.steps=11"}), one);
}

}  // namespace
}  // namespace perifrac
