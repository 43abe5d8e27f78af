// Patch tests of the ordinary state-based (LPS) and bond-based (PMB) solids
// under homogeneous deformations. Lattice-error bounds are those of the lattice
// sums in docs/models.md (delta = 3 dx, partial volumes).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "patch_support.hpp"

namespace perifrac::testing {
namespace {

constexpr double kStrain = 1e-6;

struct PatchCase {
  int dimension;
  InfluenceKind influence;
  double nu;
  double angle_deg;  // lattice rotation (2D)
};

std::string influence_label(InfluenceKind k) {
  return k == InfluenceKind::gaussian ? "gaussian" : k == InfluenceKind::constant ? "constant" : "inv_r";
}

// Deviatoric lattice error allowed at delta = 3 dx: about +-2 % for omega = 1 and 1/r,
// about +-9 % for the paper's Gaussian (alpha = 0.4).
double deviatoric_bound(InfluenceKind k) { return k == InfluenceKind::gaussian ? 0.10 : 0.03; }

template <int D>
PatchResult patch(const PatchCase& c, Deformation d, double horizon = 3.0) {
  const int cells = static_cast<int>(2 * (2 * horizon + 3) + 2);
  CaseSpec spec = block_case(D, Eigen::Vector3i(cells, cells, cells), 1e-3, SolidModel::lps,
                             c.influence, c.nu, horizon, c.angle_deg);
  return run_patch<D>(spec, displacement_gradient<D>(d, kStrain));
}

class LpsPatch : public ::testing::TestWithParam<PatchCase> {};

TEST_P(LpsPatch, HomogeneousDeformations) {
  const PatchCase c = GetParam();
  for (Deformation d : {Deformation::isotropic, Deformation::uniaxial_axis, Deformation::uniaxial_45,
                        Deformation::shear_axis, Deformation::shear_45}) {
    SCOPED_TRACE(name_of(d));
    const PatchResult r = c.dimension == 2 ? patch<2>(c, d) : patch<3>(c, d);
    ASSERT_GT(r.interior, 0);
    std::printf("  %dD %-8s nu=%.2f angle=%2.0f %-14s interior %5ld  |f|/scale %.2e  theta err/strain %.2e  energy %.5f  dev %.4f\n",
                c.dimension, influence_label(c.influence).c_str(), c.nu, c.angle_deg, name_of(d), r.interior,
                r.max_force_ratio, r.max_dilatation_error, r.energy_ratio, r.deviatoric_ratio);
    // Interior force density vanishes to round-off (the scale is E strain / dx).
    EXPECT_LT(r.max_force_ratio, 1e-7);
    // Dilatation is exact to geometric nonlinearity (relative error <= strain).
    EXPECT_LE(r.max_dilatation_error, 2 * kStrain) << "theta error / strain";
    if (d == Deformation::isotropic) {
      EXPECT_NEAR(r.energy_ratio, 1.0, kStrain);
    } else {
      EXPECT_NEAR(r.deviatoric_ratio, 1.0, deviatoric_bound(c.influence))
          << "deviatoric energy ratio " << r.deviatoric_ratio;
    }
    RecordProperty(fmt::format("{}_deviatoric_ratio", name_of(d)), fmt::format("{:.4f}", r.deviatoric_ratio));
  }
}

std::vector<PatchCase> lps_cases() {
  std::vector<PatchCase> cases;
  for (InfluenceKind k : {InfluenceKind::gaussian, InfluenceKind::constant, InfluenceKind::inverse_distance})
    for (double nu : {0.2, 0.37}) {
      cases.push_back({2, k, nu, 0.0});
      cases.push_back({2, k, nu, 45.0});
      cases.push_back({2, k, nu, 30.0});
      cases.push_back({3, k, nu, 0.0});
    }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(All, LpsPatch, ::testing::ValuesIn(lps_cases()),
                         [](const auto& param_info) {
                           const PatchCase& c = param_info.param;
                           return fmt::format("d{}_{}_nu{:02.0f}_angle{:.0f}", c.dimension,
                                              influence_label(c.influence), c.nu * 100, c.angle_deg);
                         });

// The deviatoric lattice error shrinks as the horizon spans more spacings.
class LpsLatticeConvergence : public ::testing::TestWithParam<PatchCase> {};

TEST_P(LpsLatticeConvergence, ErrorFallsWithHorizon) {
  const PatchCase c = GetParam();
  for (Deformation d : {Deformation::uniaxial_axis, Deformation::shear_axis}) {
    SCOPED_TRACE(name_of(d));
    double previous = 1e9;
    for (double horizon : {3.0, 4.0, 6.0}) {
      const PatchResult r = c.dimension == 2 ? patch<2>(c, d, horizon) : patch<3>(c, d, horizon);
      const double error = std::abs(r.deviatoric_ratio - 1.0);
      std::printf("  %dD %s %s delta=%.0fdx: deviatoric ratio %.4f\n", c.dimension,
                  influence_label(c.influence).c_str(), name_of(d), horizon, r.deviatoric_ratio);
      EXPECT_LT(error, previous) << "at delta = " << horizon << " dx";
      previous = error;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(All, LpsLatticeConvergence,
                         ::testing::Values(PatchCase{2, InfluenceKind::gaussian, 0.25, 0.0},
                                           PatchCase{2, InfluenceKind::constant, 0.25, 0.0},
                                           PatchCase{3, InfluenceKind::gaussian, 0.25, 0.0}),
                         [](const auto& param_info) {
                           return fmt::format("d{}_{}", param_info.param.dimension,
                                              influence_label(param_info.param.influence));
                         });

// PMB has a fixed Poisson ratio of 1/4 (3D and plane strain): there it matches
// linear elasticity up to the lattice error of its micromodulus, calibrated on
// the continuum. The Gaussian concentrates the weight within about 1.2 dx, so its
// lattice error at delta = 3 dx is large (up to ~25 % in shear) and must fall
// with delta / dx; omega = 1 and 1/r stay within ~5 %.
class PmbPatch : public ::testing::TestWithParam<PatchCase> {};

template <int D>
PatchResult pmb_patch(const PatchCase& c, Deformation d, double horizon) {
  const int cells = static_cast<int>(2 * (2 * horizon + 3) + 2);
  CaseSpec spec = block_case(D, Eigen::Vector3i(cells, cells, cells), 1e-3, SolidModel::pmb,
                             c.influence, 0.25, horizon, c.angle_deg);
  return run_patch<D>(spec, displacement_gradient<D>(d, kStrain));
}

TEST_P(PmbPatch, MatchesAtFixedPoissonRatio) {
  const PatchCase c = GetParam();
  const bool gaussian = c.influence == InfluenceKind::gaussian;
  for (Deformation d : {Deformation::isotropic, Deformation::uniaxial_axis, Deformation::shear_axis}) {
    SCOPED_TRACE(name_of(d));
    const PatchResult r = c.dimension == 2 ? pmb_patch<2>(c, d, 3.0) : pmb_patch<3>(c, d, 3.0);
    ASSERT_GT(r.interior, 0);
    std::printf("  PMB %dD %s angle %.0f %s: energy ratio %.4f, |f|/scale %.2e\n", c.dimension,
                influence_label(c.influence).c_str(), c.angle_deg, name_of(d), r.energy_ratio,
                r.max_force_ratio);
    EXPECT_LT(r.max_force_ratio, 1e-7);
    EXPECT_NEAR(r.energy_ratio, 1.0, gaussian ? 0.30 : 0.06) << "energy ratio " << r.energy_ratio;
    if (gaussian && c.dimension == 2) {
      const PatchResult wide = pmb_patch<2>(c, d, 6.0);
      std::printf("  PMB 2D gaussian delta=6dx %s: energy ratio %.4f\n", name_of(d), wide.energy_ratio);
      EXPECT_NEAR(wide.energy_ratio, 1.0, 0.05);
      EXPECT_LT(std::abs(wide.energy_ratio - 1), std::abs(r.energy_ratio - 1) + 1e-3);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(All, PmbPatch,
                         ::testing::Values(PatchCase{2, InfluenceKind::constant, 0.25, 0.0},
                                           PatchCase{2, InfluenceKind::gaussian, 0.25, 0.0},
                                           PatchCase{2, InfluenceKind::inverse_distance, 0.25, 45.0},
                                           PatchCase{3, InfluenceKind::constant, 0.25, 0.0},
                                           PatchCase{3, InfluenceKind::gaussian, 0.25, 0.0},
                                           PatchCase{3, InfluenceKind::inverse_distance, 0.25, 0.0}),
                         [](const auto& param_info) {
                           return fmt::format("d{}_{}_angle{:.0f}", param_info.param.dimension,
                                              influence_label(param_info.param.influence), param_info.param.angle_deg);
                         });

}  // namespace
}  // namespace perifrac::testing
