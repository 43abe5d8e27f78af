// Patch tests on a jittered lattice (issue 18, part 5): a homogeneous deformation
// y = X + H (X - c) of a block whose points moved by up to A dx from the lattice. The
// families lose the lattice's point symmetry (sum_j omega xi_ij V_j = 0, equal shape
// tensors), which is what cancels the interior force of LPS, and also the correspondence
// model's: its F and P are exact on any family, but its force under a uniform P,
// f_i = P sum_j omega V_j (K_i^-1 + K_j^-1) xi_ij, is zero by that symmetry only. The
// numbers are in docs/validation.md ("Solid patch tests").
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdio>

#include "patch_support.hpp"
#include "perifrac/solid/solid_forces.hpp"

namespace perifrac::testing {
namespace {

constexpr double kStrain = 1e-6;

// The largest |f| / (E |H| / dx) over points two horizons (and two spacings) inside the
// block, |H| the largest component of H, over the deformations of the LPS patch test.
template <int D>
double interior_force_ratio(SolidModel model, double amplitude, long seed = 1) {
  const int cells = 26;
  CaseSpec spec = block_case(D, Eigen::Vector3i(cells, cells, cells), 1e-3, model,
                             InfluenceKind::gaussian, 0.25);
  spec.bodies[0].jitter_amplitude = amplitude;
  spec.bodies[0].jitter_seed = seed;
  double worst = 0;
  for (Deformation d : {Deformation::isotropic, Deformation::uniaxial_axis, Deformation::shear_axis,
                        Deformation::shear_45}) {
    Simulation<D> sim(spec);
    auto& p = sim.points();
    const Mat<D> h = displacement_gradient<D>(d, kStrain);
    Vec<D> centre = Vec<D>::Zero(), lo = p.reference.front(), hi = p.reference.front();
    for (const auto& x : p.reference) {
      centre += x;
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    centre /= static_cast<double>(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      p.position[i] = p.reference[i] + h * (p.reference[i] - centre);
    sim.compute_forces(false);
    const double scale = sim.laws().front().youngs_modulus * kStrain / spec.spacing;
    const double margin = 2 * spec.horizon() + 2.01 * spec.spacing;
    long counted = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      bool inside = true;
      for (int k = 0; k < D; ++k)
        inside = inside && p.reference[i][k] - lo[k] >= margin && hi[k] - p.reference[i][k] >= margin;
      if (!inside) continue;
      ++counted;
      worst = std::max(worst, p.internal_force[i].norm() / scale);
    }
    EXPECT_GT(counted, 0);
  }
  return worst;
}

// The regular lattice (amplitude 0) passes to round-off, as in test_patch.cpp: the
// measurement itself is sound.
TEST(IrregularPatch, RegularLatticeIsExact) {
  EXPECT_LT(interior_force_ratio<2>(SolidModel::lps, 0.0), 1e-7);
  EXPECT_LT(interior_force_ratio<2>(SolidModel::correspondence, 0.0), 1e-7);
}

// Measured with seed 1 (std::mt19937_64 and std::seed_seq are specified exactly, so the
// points are the same everywhere): 0.300 at A = 0.1, 0.705 at A = 0.25, about 3 A.
TEST(IrregularPatch, LpsInteriorForceOnAJitteredLattice) {
  const double small = interior_force_ratio<2>(SolidModel::lps, 0.1);
  const double large = interior_force_ratio<2>(SolidModel::lps, 0.25);
  std::printf("  LPS 2D gaussian delta = 3 dx: max interior |f| / (E |H| / dx) = %.3e at A = 0.1, "
              "%.3e at A = 0.25\n", small, large);
  RecordProperty("lps_force_ratio_A0.1", fmt::format("{:.3e}", small));
  RecordProperty("lps_force_ratio_A0.25", fmt::format("{:.3e}", large));
  EXPECT_GT(small, 0.1);  // not round-off: the jitter breaks the lattice's symmetry
  EXPECT_GT(large, small);
  EXPECT_LT(small, 0.4);
  EXPECT_LT(large, 0.9);
}

// Measured with seed 1: 0.301 at A = 0.1, 0.712 at A = 0.25 (as LPS, to 1 %), while F is
// exact to round-off at every point.
TEST(IrregularPatch, CorrespondenceInteriorForceOnAJitteredLattice) {
  const double small = interior_force_ratio<2>(SolidModel::correspondence, 0.1);
  const double large = interior_force_ratio<2>(SolidModel::correspondence, 0.25);
  std::printf("  correspondence 2D gaussian delta = 3 dx: max interior |f| / (E |H| / dx) = %.3e at "
              "A = 0.1, %.3e at A = 0.25\n", small, large);
  RecordProperty("correspondence_force_ratio_A0.1", fmt::format("{:.3e}", small));
  RecordProperty("correspondence_force_ratio_A0.25", fmt::format("{:.3e}", large));
  EXPECT_GT(small, 0.1);
  EXPECT_GT(large, small);
  EXPECT_LT(small, 0.4);
  EXPECT_LT(large, 0.9);

  // The deformation gradient is exact on the jittered families (a general, non-symmetric H).
  CaseSpec spec = block_case(2, Eigen::Vector3i(26, 26, 1), 1e-3, SolidModel::correspondence,
                             InfluenceKind::gaussian, 0.25);
  spec.bodies[0].jitter_amplitude = 0.25;
  spec.bodies[0].jitter_seed = 1;
  Simulation<2> sim(spec);
  auto& p = sim.points();
  Mat<2> h;
  h << 1e-3, -4e-4, 7e-4, 2e-4;
  for (std::size_t i = 0; i < p.size(); ++i) p.position[i] = p.reference[i] + h * p.reference[i];
  SolidForces<2> solid(sim.laws(), 2);
  solid.compute(p, sim.bonds(), false);
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    worst = std::max(worst, (solid.correspondence().deformation_gradient(static_cast<Index>(i)) -
                             (Mat<2>::Identity() + h)).norm() / h.norm());
  std::printf("  correspondence 2D A = 0.25: max |F - (I + H)| / |H| = %.2e over every point\n", worst);
  EXPECT_LT(worst, 1e-10);
}

}  // namespace
}  // namespace perifrac::testing
