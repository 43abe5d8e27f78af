// Micro-benchmarks of the solid bond loops: one force evaluation (breaking
// check, dilatation, force) of a block, reported per bond half.
#include <benchmark/benchmark.h>

#include "case_builder.hpp"
#include "perifrac/app/simulation.hpp"

namespace perifrac {
namespace {

template <int D>
void solid_forces(benchmark::State& state, SolidModel model, InfluenceKind influence, bool partial) {
  const int cells = static_cast<int>(state.range(0));
  CaseSpec spec = testing::block_case(D, Eigen::Vector3i(cells, cells, cells), 1e-3, model,
                                      influence, 0.25);
  spec.partial_volumes = partial;
  Simulation<D> sim(spec);
  auto& p = sim.points();
  for (std::size_t i = 0; i < p.size(); ++i) p.position[i] = p.reference[i] * (1 + 1e-5);
  for (auto _ : state) {
    sim.compute_forces(true);
    benchmark::DoNotOptimize(p.internal_force.data());
  }
  const double bonds = static_cast<double>(sim.bonds().bonds());
  state.counters["points"] = static_cast<double>(p.size());
  state.counters["bond_halves_per_s"] =
      benchmark::Counter(bonds, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["point_updates_per_s"] =
      benchmark::Counter(static_cast<double>(p.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void Lps3dInverseR(benchmark::State& s) { solid_forces<3>(s, SolidModel::lps, InfluenceKind::inverse_distance, false); }
void Lps3dGaussianPartial(benchmark::State& s) { solid_forces<3>(s, SolidModel::lps, InfluenceKind::gaussian, true); }
void Pmb3dConstant(benchmark::State& s) { solid_forces<3>(s, SolidModel::pmb, InfluenceKind::constant, false); }
void Lps2dGaussianPartial(benchmark::State& s) { solid_forces<2>(s, SolidModel::lps, InfluenceKind::gaussian, true); }

BENCHMARK(Lps3dInverseR)->Arg(30)->Unit(benchmark::kMillisecond);
BENCHMARK(Lps3dGaussianPartial)->Arg(30)->Unit(benchmark::kMillisecond);
BENCHMARK(Pmb3dConstant)->Arg(30)->Unit(benchmark::kMillisecond);
BENCHMARK(Lps2dGaussianPartial)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace perifrac

BENCHMARK_MAIN();
