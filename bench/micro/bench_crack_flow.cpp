// Micro-benchmark of the coupled crack flow's step (advance_crack_fluid,
// fluid/crack_fluid_step.hpp) on the cells of a square crack surface: n x n cells of one
// spacing (1 mm) with their four links, as a crack on a lattice plane of a 3D body (in 2D a
// crack is a path of cells and the solve is negligible, docs/performance.md). Water, filled
// cells of 0.1 mm opening, a mass source at the centre cell, the solid's compliance
// dt^2 B^T M^-1 B of a rock face point each side (diagonal: each face point has one cell
// on a lattice plane), dt 2e-7 s. Reported per cell ("cells_per_s").
#include <benchmark/benchmark.h>

#include "perifrac/fluid/crack_fluid_step.hpp"

namespace perifrac {
namespace {

CrackFlowNetwork square_crack(int n, double h, double w) {
  CrackFlowNetwork net;
  const auto id = [n](int i, int j) { return static_cast<Index>(i * n + j); };
  for (int c = 0; c < n * n; ++c) {
    net.area.push_back(h * h);
    net.opening.push_back(w);
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i + 1 < n) net.links.push_back({{id(i, j), id(i + 1, j)}, h, h, w});
      if (j + 1 < n) net.links.push_back({{id(i, j), id(i, j + 1)}, h, h, w});
    }
  return net;
}

void BM_CrackFlowStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double h = 1e-3, w = 1e-4, dt = 2e-7, rho_solid = 2500;
  FluidMaterial water;
  water.rho0 = 1000;
  water.c0 = 1500;
  water.n = 7;
  water.mu = 1e-3;
  const CrackFlowNetwork net = square_crack(n, h, w);
  const std::size_t cells = net.cells();
  CrackStorage storage;
  storage.volume.assign(cells, w * h * h);
  storage.bulk_modulus.assign(cells, water.rho0 * water.c0 * water.c0);
  storage.compliance.resize(static_cast<Eigen::Index>(cells), static_cast<Eigen::Index>(cells));
  const double face_mass = rho_solid * h * h * h;
  for (std::size_t a = 0; a < cells; ++a)  // two faces, each p A on a point of mass face_mass
    storage.compliance.insert(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(a)) =
        dt * dt * 2 * (h * h) * (h * h) / face_mass;
  std::vector<double> source(cells, 0.0);
  source[static_cast<std::size_t>(n / 2) * n + n / 2] = 1e-3;  // kg/s
  // Filled at 2 kPa: a crack exactly at its filling threshold makes the active set cycle
  // (noted in docs/performance.md).
  std::vector<double> mass(cells, water.rho0 * w * h * h * (1 + 2e3 / (water.rho0 * water.c0 * water.c0)));
  double rounds = 0;
  for (auto _ : state) {
    const CrackFluidStepResult r = advance_crack_fluid(water, net, storage, dt, mass, source);
    rounds += r.active_set_rounds;
    benchmark::DoNotOptimize(r.pressure.data());
  }
  state.counters["active_set_rounds"] = benchmark::Counter(rounds, benchmark::Counter::kAvgIterations);
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_CrackFlowStep)->Arg(16)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace perifrac
