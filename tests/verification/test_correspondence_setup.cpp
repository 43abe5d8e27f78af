// Correspondence solid, continued (test_correspondence.cpp has the patch, wave, mode and
// energy tests): the stable-step bound against the largest natural frequency, symmetry
// planes (mirrored tensor state) against the whole body, and singular shape tensors.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "case_builder.hpp"
#include "perifrac/app/simulation.hpp"
#include "perifrac/solid/solid_forces.hpp"

namespace perifrac::testing {
namespace {

CaseSpec corr_case(int dimension, const Eigen::Vector3i& cells, InfluenceKind influence,
                   double stabilization = 0.1, double nu = 0.25) {
  CaseSpec spec = block_case(dimension, cells, 1e-3, SolidModel::correspondence, influence, nu);
  spec.materials["m"].stabilization = stabilization;
  return spec;
}

// omega_max dt_stable, with omega_max^2 the largest eigenvalue of M^-1 K (the forces are
// linear in the displacement: small-strain law, linear z), by power iteration. Velocity
// Verlet is stable for omega dt < 2, so the automatic step (0.8 dt_stable) is stable
// when this is below 2 / 0.8 = 2.5; below 2 the bound itself is safe.
template <int D>
double omega_dt(const CaseSpec& spec, int iterations) {
  Simulation<D> sim(spec);
  auto& p = sim.points();
  const std::size_t n = p.size();
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Vec<D>> u(n);
  for (auto& v : u)
    for (int c = 0; c < D; ++c) v[c] = uniform(rng);
  double lambda = 0;
  const double amplitude = 1e-9;
  for (int it = 0; it < iterations; ++it) {
    double norm = 0;
    for (const auto& v : u) norm = std::max(norm, v.cwiseAbs().maxCoeff());
    for (std::size_t i = 0; i < n; ++i) p.position[i] = p.reference[i] + (amplitude / norm) * u[i];
    sim.compute_forces(false);
    double uu = 0, ua = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec<D> a = -p.internal_force[i] / p.density[i];  // M^-1 K u (times amplitude / norm)
      uu += u[i].squaredNorm() * amplitude / norm;
      ua += u[i].dot(a);
      u[i] = a;
    }
    lambda = ua / uu;
  }
  return std::sqrt(lambda) * sim.stable_dt();
}

TEST(CorrespondenceStableStep, BoundCoversTheHighestFrequency) {
  double r2_at_0_1 = 0;  // 2D omega = 1, G_s = 0.1: compared with LPS below
  for (double g : {0.0, 0.1, 1.0}) {
    const double r2 = omega_dt<2>(corr_case(2, Eigen::Vector3i(16, 16, 1), InfluenceKind::constant, g), 300);
    const double r2g = omega_dt<2>(corr_case(2, Eigen::Vector3i(16, 16, 1), InfluenceKind::gaussian, g), 300);
    const double r3 = omega_dt<3>(corr_case(3, Eigen::Vector3i(9, 9, 9), InfluenceKind::constant, g), 150);
    std::printf("  G_s = %.1f: omega_max dt_stable = %.3f (2D omega = 1), %.3f (2D Gaussian), %.3f (3D omega = 1)\n",
                g, r2, r2g, r3);
    RecordProperty(fmt::format("omega_dt_2d_G{:.1f}", g), fmt::format("{:.3f}", r2));
    if (g == 0.1) r2_at_0_1 = r2;
    EXPECT_LT(r2, 2.0);
    EXPECT_LT(r2g, 2.0);
    EXPECT_LT(r3, 2.0);
  }
  const double nearly_incompressible =
      omega_dt<2>(corr_case(2, Eigen::Vector3i(16, 16, 1), InfluenceKind::gaussian, 0.1, 0.45), 300);
  std::printf("  G_s = 0.1, nu = 0.45: omega_max dt_stable = %.3f (2D Gaussian)\n", nearly_incompressible);
  EXPECT_LT(nearly_incompressible, 2.0);
  // The comparison: the correspondence bound is LPS's bond stiffness with the same constants
  // plus the (non-negative) control term, for a body with the same continuum moduli. So the
  // LPS bound must itself cover LPS's highest frequency (the same Verlet limit 2), and at a
  // small control (G_s = 0.1, same block, same omega = 1) the correspondence bound can be no
  // less conservative than LPS's (docs/models.md, "Stable step").
  CaseSpec lps = block_case(2, Eigen::Vector3i(16, 16, 1), 1e-3, SolidModel::lps, InfluenceKind::constant, 0.25);
  const double r_lps = omega_dt<2>(lps, 300);
  std::printf("  for comparison, LPS 2D omega = 1: omega_max dt_stable = %.3f\n", r_lps);
  RecordProperty("omega_dt_2d_lps", fmt::format("{:.3f}", r_lps));
  EXPECT_LT(r_lps, 2.0);
  EXPECT_LE(r2_at_0_1, r_lps);
}

// A quarter of a block with symmetry planes x = 0 and y = 0 (images of images fill the
// corner) must feel the forces of the whole block under a deformation with that symmetry.
TEST(CorrespondenceSymmetry, QuarterModelMatchesWholeBlock) {
  constexpr int D = 2;
  const int half = 12;
  const double dx = 1e-3, L = half * dx;
  CaseSpec whole = corr_case(D, Eigen::Vector3i(2 * half, 2 * half, 1), InfluenceKind::gaussian);
  whole.bodies[0].region = box_region(Vec3(-L, -L, 0), Vec3(L, L, 0));
  CaseSpec quarter = corr_case(D, Eigen::Vector3i(half, half, 1), InfluenceKind::gaussian);
  for (int axis = 0; axis < 2; ++axis) {
    SymmetryPlaneSpec plane;
    plane.axis = axis;
    plane.position = 0;
    quarter.symmetry_planes.push_back(plane);
  }
  // u_x odd in x and even in y, u_y the reverse: the field is its own mirror image, so it
  // can be evaluated at the images' reference positions too.
  auto deform = [L](const Vec<D>& x) -> Vec<D> {
    const double a = 1e-6;
    Vec<D> u;
    u[0] = a * std::sin(M_PI * x[0] / (2 * L)) * (1 + x[1] * x[1] / (L * L)) + 0.3 * a * x[0] * x[1] * x[1] / (L * L * L);
    u[1] = a * std::sin(M_PI * x[1] / L) * (1 + 0.5 * x[0] * x[0] / (L * L));
    return x + u;
  };
  Simulation<D> full(whole), part(quarter);
  for (auto* sim : {&full, &part}) {
    auto& p = sim->points();
    for (std::size_t i = 0; i < p.size(); ++i) p.position[i] = deform(p.reference[i]);
    sim->compute_forces(false);
  }
  std::map<std::pair<long, long>, std::size_t> index;
  const auto& pf = full.points();
  auto key = [dx](const Vec<D>& x) {
    return std::make_pair(std::lround(x[0] / dx - 0.5), std::lround(x[1] / dx - 0.5));
  };
  double scale = 0;
  for (std::size_t i = 0; i < pf.size(); ++i) {
    index[key(pf.reference[i])] = i;
    scale = std::max(scale, pf.internal_force[i].norm());
  }
  const auto& pq = part.points();
  double worst = 0;
  ASSERT_GT(pq.size(), part.real_points());
  for (std::size_t i = 0; i < part.real_points(); ++i) {
    const std::size_t j = index.at(key(pq.reference[i]));
    worst = std::max(worst, (pq.internal_force[i] - pf.internal_force[j]).norm() / scale);
  }
  std::printf("  quarter model with mirrors vs whole block: max |df| / max |f| = %.2e\n", worst);
  RecordProperty("max_relative_difference", fmt::format("{:.2e}", worst));
  EXPECT_LT(worst, 1e-9);
}

// A point left with a single intact bond has a singular shape tensor: zero force state,
// F = I, P = 0, and every force stays finite.
TEST(CorrespondenceShape, SingularFamilyGetsZeroForceState) {
  constexpr int D = 2;
  Simulation<D> sim(corr_case(D, Eigen::Vector3i(10, 10, 1), InfluenceKind::constant));
  auto& p = sim.points();
  BondFamilies& bonds = sim.bonds();
  std::size_t centre = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if ((p.reference[i] - Vec<D>(5e-3, 5e-3)).norm() < (p.reference[centre] - Vec<D>(5e-3, 5e-3)).norm())
      centre = i;
  for (std::int64_t k = bonds.offset[centre] + 1; k < bonds.offset[centre + 1]; ++k) {
    bonds.intact[k] = 0;
    const Index j = bonds.partner[k];
    for (std::int64_t q = bonds.offset[j]; q < bonds.offset[j + 1]; ++q)
      if (bonds.partner[q] == static_cast<Index>(centre)) bonds.intact[q] = 0;
  }
  for (std::size_t i = 0; i < p.size(); ++i) p.position[i] = 1.001 * p.reference[i];
  SolidForces<D> solid(sim.laws(), D);
  solid.compute(p, bonds, false);
  const CorrespondenceForces<D>& corr = solid.correspondence();
  EXPECT_EQ(corr.singular_points(), 1);
  EXPECT_TRUE(corr.stress(static_cast<Index>(centre), p).isZero(0.0));
  EXPECT_TRUE(corr.deformation_gradient(static_cast<Index>(centre)).isIdentity(0.0));
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_TRUE(p.internal_force[i].allFinite());
  std::vector<double> w;
  solid.energy_density(p, bonds, w);
  EXPECT_EQ(w[centre], 0.0);
}

}  // namespace
}  // namespace perifrac::testing
