// Micro-benchmarks of the fluid bond loops (docs/fluid.md, docs/performance.md) on a
// jittered 3D lattice block (delta = 3 dx, ~100 bonds a point with the faces) or a 2D
// one: shape tensor, velocity gradient (with the density gradient), momentum, artificial
// viscosity, density diffusion, bond weights and the Verlet filter / rebuild.
// Reported per bond ("bonds_per_s") so the figures compare with the roofline of
// docs/performance.md; the fixture mirrors one coupled step without walls.
#include <benchmark/benchmark.h>

#include <random>

#include "fluid_test_support.hpp"
#include "perifrac/fluid/fluid_diffusion.hpp"
#include "perifrac/fluid/fluid_forces.hpp"
#include "perifrac/fluid/fluid_fused_passes.hpp"
#include "perifrac/fluid/fluid_influence.hpp"
#include "perifrac/fluid/fluid_kinematics.hpp"
#include "perifrac/neighbors/fluid_neighbors.hpp"

namespace perifrac {
namespace {

template <int D>
struct Cloud {
  FluidMaterial mat;
  double dx = 0.005;
  FluidPoints<D> pts;
  FluidFields<D> fields;
  FluidVerletList<D> list;
  FluidReference ref;
  FluidInfluence influence;
  std::vector<double> omega;

  explicit Cloud(int side)
      : pts(testing::lattice_block<D>(side, 0.005, 0.1, 7u, 1000.0)),
        list(mat.search_radius(0.005), 0.3 * 0.005) {
    mat.rho0 = 1000;
    mat.c0 = 25;
    mat.C_l = 0.4;
    mat.C_q = 0.1;
    mat.density_diffusion = 0.1;
    ref = fluid_reference<D>(mat, dx, std::pow(dx, D));
    influence = make_fluid_influence(mat, dx);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.01, 0.01);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      for (int d = 0; d < D; ++d) pts.velocity[i][d] = u(rng);
      pts.density[i] = 1000.0 * (1.0 + 0.1 * u(rng));
    }
    pts.update_volumes();
    const FluidFamily& fam = list.update(pts.position);
    compute_bond_weights(pts.position, fam, influence, omega);
    accumulate_shape_tensors(pts, fam, omega, fields);
    finalize_shape_tensors(pts, mat, ref, fields);
    compute_pressure(pts, mat);
    accumulate_velocity_gradient(pts, fam, omega, fields, true);
    finalize_velocity_gradient(pts, fields, true);
    compute_stress(pts, mat, fields);
  }
  const FluidFamily& family() const { return list.family(); }
};

template <int D, typename Kernel>
void run(benchmark::State& state, Kernel&& kernel) {
  Cloud<D> c(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    kernel(c);
    benchmark::ClobberMemory();
  }
  const double bonds = static_cast<double>(c.family().bonds());
  state.counters["points"] = static_cast<double>(c.pts.size());
  state.counters["bonds_per_point"] = bonds / static_cast<double>(c.pts.size());
  state.counters["bonds_per_s"] = benchmark::Counter(bonds, benchmark::Counter::kIsIterationInvariantRate);
}

template <int D>
void ShapeTensor(benchmark::State& s) {
  run<D>(s, [](Cloud<D>& c) {
    accumulate_shape_tensors(c.pts, c.family(), c.omega, c.fields);
    finalize_shape_tensors(c.pts, c.mat, c.ref, c.fields);
  });
}
template <int D>
void VelocityGradient(benchmark::State& s) {
  run<D>(s, [](Cloud<D>& c) {
    accumulate_velocity_gradient(c.pts, c.family(), c.omega, c.fields, true);
    finalize_velocity_gradient(c.pts, c.fields, true);
  });
}
template <int D>
void Momentum(benchmark::State& s) {
  const Vec<D> g = Vec<D>::Zero();
  run<D>(s, [&g](Cloud<D>& c) { compute_momentum(c.pts, c.family(), c.omega, g, c.fields); });
}
template <int D>
void ArtificialViscosity(benchmark::State& s) {
  run<D>(s, [](Cloud<D>& c) {
    add_artificial_viscosity(c.pts, c.family(), c.omega, c.mat, c.mat.horizon(c.dx), c.fields,
                             c.fields.force);
  });
}
template <int D>
void DensityDiffusion(benchmark::State& s) {
  run<D>(s, [](Cloud<D>& c) { add_density_diffusion(c.pts, c.family(), c.omega, c.mat, c.ref, c.dx, c.fields); });
}
template <int D>
void BondWeights(benchmark::State& s) {
  run<D>(s, [](Cloud<D>& c) { compute_bond_weights(c.pts.position, c.family(), c.influence, c.omega); });
}
// The per-step family update without a rebuild (the filter of the candidates).
template <int D>
void NeighbourFilter(benchmark::State& s) {
  run<D>(s, [](Cloud<D>& c) { c.list.update(c.pts.position); });
}
// A full rebuild (cell grid and candidates) plus the filter, as after a move > skin/2.
template <int D>
void NeighbourRebuild(benchmark::State& s) {
  run<D>(s, [](Cloud<D>& c) {
    c.list.invalidate();
    c.list.update(c.pts.position);
  });
}

// The bond sweeps of one coupled step's force evaluation (no walls), as the standalone
// kernels (five sweeps) and as the two fused passes the fluid system uses.
template <int D>
void ForceSweepsSeparate(benchmark::State& s) {
  const Vec<D> g = Vec<D>::Zero();
  run<D>(s, [&g](Cloud<D>& c) {
    accumulate_shape_tensors(c.pts, c.family(), c.omega, c.fields);
    finalize_shape_tensors(c.pts, c.mat, c.ref, c.fields);
    accumulate_velocity_gradient(c.pts, c.family(), c.omega, c.fields);
    finalize_velocity_gradient(c.pts, c.fields);
    compute_stress(c.pts, c.mat, c.fields);
    compute_momentum(c.pts, c.family(), c.omega, g, c.fields);
    add_artificial_viscosity(c.pts, c.family(), c.omega, c.mat, c.mat.horizon(c.dx), c.fields,
                             c.fields.force);
  });
}
template <int D>
void ForceSweepsFused(benchmark::State& s) {
  const Vec<D> g = Vec<D>::Zero();
  run<D>(s, [&g](Cloud<D>& c) {
    accumulate_shape_gradient_and_viscosity_rates(c.pts, c.family(), c.omega, c.mat, c.fields);
    finalize_shape_tensors(c.pts, c.mat, c.ref, c.fields);
    finalize_velocity_gradient(c.pts, c.fields);
    compute_stress(c.pts, c.mat, c.fields);
    finalize_viscosity_factors(c.pts, c.mat, c.mat.horizon(c.dx), c.fields);
    compute_momentum_and_viscosity(c.pts, c.family(), c.omega, c.mat, g, c.fields);
  });
}

// 3D: 40^3 = 64 000 points (~100 bonds a point with the faces); 2D: 300^2 points.
#define PERIFRAC_FLUID_BENCH(NAME)                                              \
  BENCHMARK(NAME<3>)->Name(#NAME "3d")->Arg(40)->Unit(benchmark::kMillisecond); \
  BENCHMARK(NAME<2>)->Name(#NAME "2d")->Arg(300)->Unit(benchmark::kMillisecond);
PERIFRAC_FLUID_BENCH(ShapeTensor)
PERIFRAC_FLUID_BENCH(VelocityGradient)
PERIFRAC_FLUID_BENCH(Momentum)
PERIFRAC_FLUID_BENCH(ArtificialViscosity)
PERIFRAC_FLUID_BENCH(DensityDiffusion)
PERIFRAC_FLUID_BENCH(BondWeights)
PERIFRAC_FLUID_BENCH(NeighbourFilter)
PERIFRAC_FLUID_BENCH(NeighbourRebuild)
PERIFRAC_FLUID_BENCH(ForceSweepsSeparate)
PERIFRAC_FLUID_BENCH(ForceSweepsFused)
#undef PERIFRAC_FLUID_BENCH

}  // namespace
}  // namespace perifrac
