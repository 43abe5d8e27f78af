// For a given thread count, a run is bitwise identical from one run to the next
// (no atomics, no reductions whose order depends on scheduling).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "case_builder.hpp"
#include "perifrac/app/simulation.hpp"

namespace perifrac::testing {
namespace {

std::vector<double> run_and_collect(int threads) {
  omp_set_num_threads(threads);
  CaseSpec spec = block_case(2, Eigen::Vector3i(40, 20, 1), 1e-3, SolidModel::lps,
                             InfluenceKind::gaussian, 0.3);
  spec.materials["m"].fracture.kind = FractureSpec::Kind::critical_stretch;
  spec.materials["m"].fracture.value = 2e-3;
  BoundarySpec pull;
  pull.name = "pull";
  pull.region = box_region(Vec3(0.037, 0, 0), Vec3(0.04, 0.02, 0));
  pull.velocity[0] = 5.0;
  spec.boundaries.push_back(pull);
  BoundarySpec hold;
  hold.name = "hold";
  hold.region = box_region(Vec3(0, 0, 0), Vec3(0.003, 0.02, 0));
  hold.fixed[0] = hold.fixed[1] = true;
  spec.boundaries.push_back(hold);
  Simulation<2> sim(spec);
  sim.initialise();
  for (int s = 0; s < 250; ++s) sim.step();
  EXPECT_GT(sim.broken_bond_halves(), 0) << "the run must break bonds to be a fair test";
  std::vector<double> state;
  for (std::size_t i = 0; i < sim.points().size(); ++i) {
    for (int d = 0; d < 2; ++d) state.push_back(sim.points().position[i][d]);
    state.push_back(sim.points().damage[i]);
  }
  state.push_back(sim.energies().total());
  return state;
}

TEST(Determinism, IdenticalRunToRunForAGivenThreadCount) {
  for (int threads : {1, 2}) {
    const std::vector<double> a = run_and_collect(threads);
    const std::vector<double> b = run_and_collect(threads);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0) << threads << " threads";
  }
}

TEST(Determinism, IndependentOfTheThreadCount) {
  // Each point sums its own bonds in a fixed order, so even the thread count
  // does not change the result.
  const std::vector<double> one = run_and_collect(1);
  const std::vector<double> two = run_and_collect(2);
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace perifrac::testing
