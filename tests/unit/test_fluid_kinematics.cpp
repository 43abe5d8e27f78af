// Fluid kinematics: EoS, shape tensor, velocity gradient, continuity, Shepard filter.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fluid_test_support.hpp"

#include "perifrac/fluid/equation_of_state.hpp"
#include "perifrac/fluid/fluid_filters.hpp"
#include "perifrac/fluid/fluid_kinematics.hpp"

namespace perifrac {
namespace {

constexpr double kRho0 = 998.0;

template <int D>
FluidPoints<D> lattice_block(int side, double dx, double jitter, unsigned seed) {
  return testing::lattice_block<D>(side, dx, jitter, seed, kRho0);
}
using testing::deep_inside;

FluidMaterial water() {
  FluidMaterial m;
  m.rho0 = kRho0;
  m.c0 = 50;
  m.n = 7;
  return m;
}

template <int D>
struct Prepared {
  FluidVerletList<D> list;
  std::vector<double> omega;
  FluidFields<D> fields;
  FluidReference ref;
};

template <int D>
void prepare(FluidPoints<D>& pts, const FluidMaterial& m, double dx, Prepared<D>& out) {
  const FluidFamily& fam = out.list.update(pts.position);
  compute_bond_weights<D>(pts.position, fam, make_fluid_influence(m, dx), out.omega);
  out.ref = fluid_reference<D>(m, dx, std::pow(dx, D));
  compute_shape_tensors<D>(pts, fam, out.omega, m, out.ref, out.fields);
}

TEST(FluidEoS, TaitRoundTripAndReference) {
  FluidMaterial m = water();
  m.p_b = 1234.5;
  EXPECT_DOUBLE_EQ(tait_pressure(m, m.rho0), m.p_b);
  for (double rho : {900.0, 990.0, 998.0, 1001.0, 1050.0}) {
    const double p = tait_pressure(m, rho);
    EXPECT_NEAR(tait_density(m, p), rho, 1e-12 * rho);
    // Prefactor rho0 c0^2 / n: dp/drho at rho0 is c0^2.
  }
  const double h = 1e-4;
  EXPECT_NEAR((tait_pressure(m, m.rho0 + h) - tait_pressure(m, m.rho0 - h)) / (2 * h),
              m.c0 * m.c0, 1e-6 * m.c0 * m.c0);
  EXPECT_DOUBLE_EQ(tait_sound_speed2(m, m.rho0), m.c0 * m.c0);
  EXPECT_EQ(tait_density(m, m.p_b - 10 * m.tait_b()), 0.0);
}

TEST(FluidShapeTensor, FlooredInverse) {
  // M = Q diag(lambda) Q^T with a known rotation.
  const double a = 0.3, b = -1.1;
  const Mat<3> Q = (Eigen::AngleAxisd(a, Vec3::UnitZ()) *
                    Eigen::AngleAxisd(b, Vec3(1, 1, 0).normalized()))
                       .toRotationMatrix();
  const Vec<3> lambda(5.0, 0.01, 2.0);
  const Mat<3> M = Q * lambda.asDiagonal() * Q.transpose();
  bool floored = true;
  const Mat<3> exact = floored_inverse<3>(M, 0.001, floored);
  EXPECT_FALSE(floored);
  EXPECT_LT((exact * M - Mat<3>::Identity()).norm(), 1e-12);
  const Mat<3> cut = floored_inverse<3>(M, 0.5, floored);
  EXPECT_TRUE(floored);
  const Vec<3> expect_inv(1 / 5.0, 1 / 0.5, 1 / 2.0);
  EXPECT_LT((cut - Q * expect_inv.asDiagonal() * Q.transpose()).norm(), 1e-12);
  // Singular (rank one) in 2D: both missing directions get the floor.
  const Vec<2> e(0.6, 0.8);
  const Mat<2> R1 = 4.0 * e * e.transpose();
  const Mat<2> inv = floored_inverse<2>(R1, 0.25, floored);
  EXPECT_TRUE(floored);
  const Vec<2> t(-0.8, 0.6);
  EXPECT_NEAR(e.dot(inv * e), 0.25, 1e-14);
  EXPECT_NEAR(t.dot(inv * t), 4.0, 1e-13);
  EXPECT_NEAR(e.dot(inv * t), 0.0, 1e-13);
}

template <int D>
void check_linear_field(double jitter) {
  const int side = D == 2 ? 14 : 10;
  const double dx = 0.1;
  FluidPoints<D> pts = lattice_block<D>(side, dx, jitter, 7 + D);
  const FluidMaterial m = water();
  Prepared<D> prep{FluidVerletList<D>(m.search_radius(dx), 0.3 * dx), {}, {}, {}};
  // Linear field v = v0 + G x and density gradient.
  Mat<D> G;
  Vec<D> v0, grad;
  for (int r = 0; r < D; ++r) {
    v0[r] = 0.3 - 0.2 * r;
    grad[r] = 5.0 + r;
    for (int c = 0; c < D; ++c) G(r, c) = 0.7 * std::sin(1.0 + 3 * r + c);
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pts.velocity[i] = v0 + G * pts.position[i];
    pts.density[i] = kRho0 + grad.dot(pts.position[i]);
  }
  pts.update_volumes();
  prepare<D>(pts, m, dx, prep);
  const FluidFamily& fam = prep.list.family();
  compute_velocity_gradient<D>(pts, fam, prep.omega, prep.fields, true);

  long interior = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!deep_inside<D>(static_cast<long>(i), side, 4)) continue;
    ++interior;
    // M against an independent sum.
    Mat<D> M = Mat<D>::Zero();
    for (std::size_t j = 0; j < pts.size(); ++j) {
      const Vec<D> Y = pts.position[j] - pts.position[i];
      if (j == i || Y.norm() > m.horizon(dx) * (1 + 1e-9)) continue;
      const double q = Y.norm() / (m.alpha * m.horizon(dx));
      M += std::exp(-q * q) * pts.volume[j] * Y * Y.transpose();
    }
    EXPECT_LT((prep.fields.shape[i] - M).norm(), 1e-13 * M.norm()) << i;
    EXPECT_FALSE(pts.flags[i] & kFluidShapeFloored) << i;
    // (A disordered interior, +-0.2 dx, can have support ratios down to ~0.92.)
    if (jitter == 0) {
      EXPECT_FALSE(pts.flags[i] & kFluidSurface) << i;
    }
    EXPECT_LT((prep.fields.grad_v[i] - G).norm(), 1e-12 * G.norm()) << i;
    EXPECT_NEAR(prep.fields.density_rate[i], -pts.density[i] * G.trace(),
                1e-11 * pts.density[i] * G.norm()) << i;
    EXPECT_LT((prep.fields.grad_rho[i] - grad).norm(), 1e-10 * grad.norm()) << i;
  }
  EXPECT_GT(interior, 0);
}

TEST(FluidKinematics, LinearFieldExactRegular2D) { check_linear_field<2>(0.0); }
TEST(FluidKinematics, LinearFieldExactRegular3D) { check_linear_field<3>(0.0); }
TEST(FluidKinematics, LinearFieldExactPerturbed2D) { check_linear_field<2>(0.2); }
TEST(FluidKinematics, LinearFieldExactPerturbed3D) { check_linear_field<3>(0.2); }

template <int D>
void check_surface_flags() {
  const int side = D == 2 ? 12 : 8;
  const double dx = 0.05;
  FluidPoints<D> pts = lattice_block<D>(side, dx, 0.0, 1);
  const FluidMaterial m = water();
  Prepared<D> prep{FluidVerletList<D>(m.search_radius(dx), 0.3 * dx), {}, {}, {}};
  prepare<D>(pts, m, dx, prep);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    long k = static_cast<long>(i);
    bool on_face = false;
    for (int d = 0; d < D; ++d, k /= side) on_face |= (k % side == 0 || k % side == side - 1);
    if (on_face) {
      EXPECT_TRUE(pts.flags[i] & kFluidSurface) << i;
    }
    if (deep_inside<D>(static_cast<long>(i), side, 3)) {
      EXPECT_FALSE(pts.flags[i] & kFluidSurface) << i;
      EXPECT_NEAR(prep.fields.support[i], prep.ref.gamma0, 1e-12 * prep.ref.gamma0);
      EXPECT_LT(prep.fields.support_grad[i].norm(), 1e-12 * prep.ref.gamma0 * dx);
      // Regular lattice, uniform volumes: M is isotropic, the full-support value.
      EXPECT_LT((prep.fields.shape[i] - prep.ref.m0 * Mat<D>::Identity()).norm(),
                1e-13 * prep.ref.m0) << i;
    }
  }
  // The support gradient of a corner point points into the block.
  const Vec<D> g = prep.fields.support_grad[0];
  for (int d = 0; d < D; ++d) EXPECT_GT(g[d], 0);
  // An isolated point: no neighbours, M = 0 floored to shape_floor * m0 in every direction.
  FluidPoints<D> lone = lattice_block<D>(1, dx, 0.0, 1);
  Prepared<D> p1{FluidVerletList<D>(m.search_radius(dx), 0.3 * dx), {}, {}, {}};
  prepare<D>(lone, m, dx, p1);
  EXPECT_TRUE(lone.flags[0] & kFluidShapeFloored);
  EXPECT_TRUE(lone.flags[0] & kFluidSurface);
  EXPECT_LT((p1.fields.shape_inv[0] - Mat<D>::Identity() / (m.shape_floor * p1.ref.m0)).norm(),
            1e-12 / p1.ref.m0);
}

TEST(FluidShapeTensor, SurfaceFlags2D) { check_surface_flags<2>(); }
TEST(FluidShapeTensor, SurfaceFlags3D) { check_surface_flags<3>(); }

TEST(FluidShapeTensor, ReferenceMatchesContinuum) {
  // Lattice sums close to the continuum integrals at delta = 3 dx (Gaussian, alpha 0.4).
  const FluidMaterial m = water();
  const double dx = 1.0, delta = 3.0, w = 0.4 * delta;
  const FluidReference r2 = fluid_reference<2>(m, dx, 1.0);
  const FluidReference r3 = fluid_reference<3>(m, dx, 1.0);
  const double e = std::exp(-(delta / w) * (delta / w));
  // 2D: gamma = pi w^2 (1 - e) minus the point's own cell ~ 1.
  EXPECT_NEAR(r2.gamma0, M_PI * w * w * (1 - e) - 1.0, 0.15 * r2.gamma0);
  // 2D: m0 = (1/2) int omega r^2 dA = (pi/2) w^4 (1 - e (1 + (delta/w)^2)).
  const double q2 = (delta / w) * (delta / w);
  EXPECT_NEAR(r2.m0, 0.5 * M_PI * w * w * w * w * (1 - e * (1 + q2)), 0.1 * r2.m0);
  EXPECT_GT(r3.gamma0, 0);
  EXPECT_GT(r3.m0, 0);
  EXPECT_GT(r2.mean_distance0, 1.0);
  EXPECT_LT(r2.mean_distance0, 3.0);
}

template <int D>
void check_shepard() {
  const int side = D == 2 ? 12 : 8;
  const double dx = 0.1;
  FluidPoints<D> pts = lattice_block<D>(side, dx, 0.0, 1);
  const FluidMaterial m = water();
  Prepared<D> prep{FluidVerletList<D>(m.search_radius(dx), 0.3 * dx), {}, {}, {}};
  prepare<D>(pts, m, dx, prep);
  shepard_filter<D>(pts, prep.list.family(), prep.omega);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_NEAR(pts.density[i], kRho0, 1e-12 * kRho0) << i;
    EXPECT_NEAR(pts.volume[i], pts.mass[i] / kRho0, 1e-12 * pts.volume[i]);
  }
  // Noisy densities: the filter smooths (stays inside the range, reduces the spread).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (auto& rho : pts.density) rho = kRho0 + u(rng);
  pts.update_volumes();
  auto spread = [&] {
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (deep_inside<D>(static_cast<long>(i), side, 3)) {
        lo = std::min(lo, pts.density[i]);
        hi = std::max(hi, pts.density[i]);
      }
    return hi - lo;
  };
  const double before = spread();
  shepard_filter<D>(pts, prep.list.family(), prep.omega);
  EXPECT_LT(spread(), 0.5 * before);
  for (double rho : pts.density) {
    EXPECT_GT(rho, kRho0 - 5.0);
    EXPECT_LT(rho, kRho0 + 5.0);
  }
  // skip_surface keeps the surface densities.
  const double corner = pts.density[0] = 1111.0;
  pts.update_volumes();
  shepard_filter<D>(pts, prep.list.family(), prep.omega, true);
  EXPECT_EQ(pts.density[0], corner);
}

TEST(FluidShepard, UniformLatticeGivesRho0And2DSmooths) { check_shepard<2>(); }
TEST(FluidShepard, UniformLatticeGivesRho0And3DSmooths) { check_shepard<3>(); }

}  // namespace
}  // namespace perifrac
