// Density diffusion (docs/fluid.md, fluid_diffusion.hpp): leaves linear density fields
// alone everywhere (truncated families included), damps a checkerboard, conserves
// sum V D rho/Dt.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fluid_test_support.hpp"

#include "perifrac/fluid/fluid_diffusion.hpp"
#include "perifrac/fluid/fluid_kinematics.hpp"

namespace perifrac {
namespace {

constexpr double kRho0 = 998.0;

FluidMaterial diffusive_water() {
  FluidMaterial m;
  m.rho0 = kRho0;
  m.c0 = 1500;
  m.density_diffusion = 0.1;
  return m;
}

// Rate of the diffusion term alone for the given densities (velocity zero).
template <int D>
std::vector<double> diffusion_rate(FluidPoints<D>& pts, const FluidMaterial& m, double dx) {
  FluidVerletList<D> list(m.search_radius(dx), 0.3 * dx);
  const FluidFamily& fam = list.update(pts.position);
  std::vector<double> omega;
  compute_bond_weights<D>(pts.position, fam, make_fluid_influence(m, dx), omega);
  const FluidReference ref = fluid_reference<D>(m, dx, std::pow(dx, D));
  FluidFields<D> fields;
  compute_shape_tensors<D>(pts, fam, omega, m, ref, fields);
  compute_velocity_gradient<D>(pts, fam, omega, fields, true);
  for (double& r : fields.density_rate) r = 0;

  add_density_diffusion<D>(pts, fam, omega, m, ref, dx, fields);
  return fields.density_rate;
}

template <int D>
void check_linear_field_untouched() {
  const int side = D == 2 ? 12 : 8;
  const double dx = 0.01;
  FluidPoints<D> pts = testing::lattice_block<D>(side, dx, 0.2, 5, kRho0);
  const FluidMaterial m = diffusive_water();
  for (std::size_t i = 0; i < pts.size(); ++i)  // hydrostatic-like stratification
    pts.density[i] = kRho0 * (1.0 + 0.3 * pts.position[i][D - 1] - 0.1 * pts.position[i][0]);
  pts.update_volumes();
  const std::vector<double> rate = diffusion_rate<D>(pts, m, dx);
  // grad rho is exact for a linear field wherever M is not floored (a corner point's is
  // not), so the bracket vanishes on every bond between unfloored points. Scale: the rate
  // a jump of one spacing's density difference on every bond would give,
  // kappa gamma0 |grad rho| dx with kappa gamma0 ~ 0.4 c0 / dx at delta_D = 0.1.
  const double scale = 0.4 * m.c0 / dx * kRho0 * 0.3 * dx;
  const double delta2 = std::pow(m.search_radius(dx), 2);
  long checked = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    bool near_floored = false;
    for (std::size_t j = 0; j < pts.size(); ++j)
      if ((pts.flags[j] & kFluidShapeFloored) &&
          (pts.position[j] - pts.position[i]).squaredNorm() <= delta2)
        near_floored = true;
    if (near_floored) continue;
    ++checked;
    EXPECT_NEAR(rate[i], 0.0, 1e-12 * scale) << i;
  }
  // Not vacuous: most points (2D), or those away from the cube's floored edges (3D: 219 of
  // 512), surface points among them, are checked.
  EXPECT_GT(checked, static_cast<long>((D == 2 ? 0.8 : 0.4) * static_cast<double>(pts.size())));
}

template <int D>
void check_checkerboard_damped_and_conservative() {
  const int side = D == 2 ? 12 : 8;
  const double dx = 0.01;
  FluidPoints<D> pts = testing::lattice_block<D>(side, dx, 0.0, 1, kRho0);
  const FluidMaterial m = diffusive_water();
  std::vector<double> sign(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    long parity = 0;
    for (int d = 0; d < D; ++d) parity += std::lround(pts.position[i][d] / dx);
    sign[i] = parity % 2 ? 1.0 : -1.0;
    pts.density[i] = kRho0 * (1.0 + 1e-4 * sign[i]);
  }
  pts.update_volumes();
  const std::vector<double> rate = diffusion_rate<D>(pts, m, dx);
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (testing::deep_inside<D>(static_cast<long>(i), side, 3)) {
      EXPECT_LT(rate[i] * sign[i], 0.0) << i;  // opposes the perturbation
    }
  // sum V_i D rho_i/Dt = 0 (antisymmetric pair term) for any densities.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  FluidPoints<D> jittered = testing::lattice_block<D>(side, dx, 0.2, 9, kRho0);
  for (double& rho : jittered.density) rho = kRho0 + u(rng);
  jittered.update_volumes();
  const std::vector<double> r2 = diffusion_rate<D>(jittered, m, dx);
  double sum = 0, total = 0;
  for (std::size_t i = 0; i < jittered.size(); ++i) {
    sum += jittered.volume[i] * r2[i];
    total += jittered.volume[i] * std::abs(r2[i]);
  }
  EXPECT_GT(total, 0.0);
  EXPECT_LT(std::abs(sum), 1e-12 * total);
}

TEST(FluidDensityDiffusion, LinearDensityUntouched2D) { check_linear_field_untouched<2>(); }
TEST(FluidDensityDiffusion, LinearDensityUntouched3D) { check_linear_field_untouched<3>(); }
TEST(FluidDensityDiffusion, DampsCheckerboardConservesVolumeRate2D) {
  check_checkerboard_damped_and_conservative<2>();
}
TEST(FluidDensityDiffusion, DampsCheckerboardConservesVolumeRate3D) {
  check_checkerboard_damped_and_conservative<3>();
}

}  // namespace
}  // namespace perifrac
