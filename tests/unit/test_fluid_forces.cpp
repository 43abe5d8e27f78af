// Fluid forces: momentum (Eq. 23), artificial viscosity (Eqs. 25-28), particle
// shifting (Eq. 29) and the time-step estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fluid_test_support.hpp"

#include "perifrac/fluid/fluid_filters.hpp"
#include "perifrac/fluid/fluid_forces.hpp"
#include "perifrac/fluid/fluid_kinematics.hpp"
#include "perifrac/fluid/fluid_timestep.hpp"

namespace perifrac {
namespace {

constexpr double kRho0 = 1000.0;

template <int D>
FluidPoints<D> lattice_block(int side, double dx, double jitter, unsigned seed) {
  return testing::lattice_block<D>(side, dx, jitter, seed, kRho0);
}
using testing::deep_inside;

template <int D>
long site(const Eigen::Matrix<long, D, 1>& c, int side) {
  long k = 0;
  for (int d = D - 1; d >= 0; --d) k = k * side + c[d];
  return k;
}

FluidMaterial fluid() {
  FluidMaterial m;
  m.rho0 = kRho0;
  m.c0 = 20;
  m.n = 7;
  m.p_b = 50;
  m.mu = 0.3;
  m.C_l = 0.5;
  m.C_q = 0.5;
  m.C_PST = 0.05;
  m.v_max = 2;
  return m;
}

template <int D>
struct Kernels {
  FluidMaterial m;
  double dx;
  FluidVerletList<D> list;
  std::vector<double> omega;
  FluidFields<D> fields;
  FluidReference ref;

  Kernels(const FluidMaterial& mat, double spacing)
      : m(mat), dx(spacing), list(mat.search_radius(spacing), 0.3 * spacing) {}

  const FluidFamily& family() const { return list.family(); }

  // Families, omega, M, L (with grad rho), p, sigma M^-1, momentum.
  void run(FluidPoints<D>& pts, const Vec<D>& gravity = Vec<D>::Zero()) {
    const FluidFamily& fam = list.update(pts.position);
    compute_bond_weights<D>(pts.position, fam, make_fluid_influence(m, dx), omega);
    ref = fluid_reference<D>(m, dx, std::pow(dx, D));
    compute_shape_tensors<D>(pts, fam, omega, m, ref, fields);
    compute_velocity_gradient<D>(pts, fam, omega, fields, true);
    compute_pressure<D>(pts, m);
    compute_stress<D>(pts, m, fields);
    compute_momentum<D>(pts, fam, omega, gravity, fields);
  }
};

// A random cloud: random positions (some points close together), velocities, densities.
template <int D>
FluidPoints<D> random_cloud(std::size_t n, double side, double dx, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, side), v(-1.0, 1.0), r(-15.0, 15.0);
  FluidPoints<D> pts;
  pts.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) {
      pts.position[i][d] = u(rng);
      pts.velocity[i][d] = v(rng);
    }
    pts.global_id[i] = static_cast<std::int64_t>(i);
    pts.mass[i] = kRho0 * std::pow(dx, D) * (1 + 0.1 * v(rng));
    pts.density[i] = kRho0 + r(rng);
  }
  pts.update_volumes();
  return pts;
}

template <int D>
void check_momentum_conserved() {
  const double dx = 0.1;
  const std::size_t n = D == 2 ? 500 : 800;
  FluidPoints<D> pts = random_cloud<D>(n, D == 2 ? 2.0 : 0.9, dx, 21 + D);
  Kernels<D> k(fluid(), dx);
  k.run(pts);
  Vec<D> total = Vec<D>::Zero();
  double scale = 0;
  long floored = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> mdvdt = pts.volume[i] * k.fields.force[i];  // m dv/dt = V rho dv/dt
    total += mdvdt;
    scale += mdvdt.norm();
    floored += (pts.flags[i] & kFluidShapeFloored) != 0;
  }
  EXPECT_GT(scale, 0);
  EXPECT_LT(total.norm(), 1e-12 * scale) << total.transpose();
  EXPECT_GT(floored, 0);  // the cloud has sparse spots: the floored M^-1 conserves too
  // Gravity adds exactly sum m g.
  const Vec<D> g = -9.81 * Vec<D>::Unit(D - 1);
  k.run(pts, g);
  Vec<D> with_g = Vec<D>::Zero();
  double mass = 0;
  for (std::size_t i = 0; i < n; ++i) {
    with_g += pts.volume[i] * k.fields.force[i];
    mass += pts.mass[i];
  }
  EXPECT_LT((with_g - mass * g).norm(), 1e-12 * scale);
}

TEST(FluidMomentum, PairForcesConserveMomentum2D) { check_momentum_conserved<2>(); }
TEST(FluidMomentum, PairForcesConserveMomentum3D) { check_momentum_conserved<3>(); }

template <int D>
void check_uniform_state_at_rest() {
  // Uniform lattice, uniform pressure, at rest: no force two horizons inside;
  // linear velocity: the viscous stress is uniform, so no force either.
  const int side = D == 2 ? 16 : 13;
  const double dx = 0.05;
  FluidPoints<D> pts = lattice_block<D>(side, dx, 0.0, 1);
  for (auto& rho : pts.density) rho = 1003.0;
  pts.update_volumes();
  Mat<D> G = Mat<D>::Zero();
  G(0, D - 1) = 0.8;  // simple shear
  for (std::size_t i = 0; i < pts.size(); ++i) pts.velocity[i] = G * pts.position[i];
  Kernels<D> k(fluid(), dx);
  k.run(pts);
  const double p = pts.pressure[0];
  EXPECT_GT(p, 0);
  long interior = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!deep_inside<D>(static_cast<long>(i), side, 6)) continue;
    ++interior;
    EXPECT_LT(k.fields.force[i].norm(), 1e-10 * p / dx) << i;
    const Mat<D> sigma = fluid_stress<D>(pts.pressure[i], k.fields.grad_v[i], k.m.mu);
    EXPECT_NEAR(sigma(0, D - 1), k.m.mu * 0.8, 1e-10);
    EXPECT_NEAR(sigma.trace(), -D * p, 1e-9 * p);
  }
  EXPECT_GT(interior, 0);
}

// Sum of y x (V f): a scalar in 2D, a vector in 3D.
template <int D>
Eigen::Matrix<double, D == 2 ? 1 : 3, 1> torque(const FluidPoints<D>& pts,
                                                const std::vector<Vec<D>>& f, double& scale) {
  Eigen::Matrix<double, D == 2 ? 1 : 3, 1> t;
  t.setZero();
  scale = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec<D> F = pts.volume[i] * f[i];
    if constexpr (D == 2) {
      t[0] += pts.position[i][0] * F[1] - pts.position[i][1] * F[0];
    } else {
      t += pts.position[i].cross(F);
    }
    scale += pts.position[i].norm() * F.norm();
  }
  return t;
}

template <int D>
void check_angular_momentum() {
  // With M^-1 the exact inverse everywhere (no floor active) and sigma symmetric,
  // the pair forces of Eq. 23 conserve angular momentum too (NOTES section 2).
  const int side = D == 2 ? 14 : 8;
  const double dx = 0.1;
  FluidPoints<D> pts = lattice_block<D>(side, dx, 0.25, 4);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (int d = 0; d < D; ++d) pts.velocity[i][d] = u(rng);
    pts.density[i] = kRho0 + 10 * u(rng);
  }
  pts.update_volumes();
  FluidMaterial m = fluid();
  m.shape_floor = 1e-3;
  Kernels<D> k(m, dx);
  k.run(pts);
  for (std::size_t i = 0; i < pts.size(); ++i) ASSERT_FALSE(pts.flags[i] & kFluidShapeFloored);
  double scale = 0;
  const auto t = torque<D>(pts, k.fields.force, scale);
  EXPECT_LT(t.norm(), 1e-12 * scale);
  // The artificial viscosity is central: it conserves angular momentum as well.
  std::vector<Vec<D>> f(pts.size(), Vec<D>::Zero());
  add_artificial_viscosity<D>(pts, k.family(), k.omega, k.m, k.m.horizon(dx), k.fields, f);
  const auto tv = torque<D>(pts, f, scale);
  EXPECT_GT(scale, 0);
  EXPECT_LT(tv.norm(), 1e-12 * scale);
}

TEST(FluidMomentum, AngularMomentumWithoutFloor2D) { check_angular_momentum<2>(); }
TEST(FluidMomentum, AngularMomentumWithoutFloor3D) { check_angular_momentum<3>(); }

TEST(FluidMomentum, UniformStateHasNoInteriorForce2D) { check_uniform_state_at_rest<2>(); }
TEST(FluidMomentum, UniformStateHasNoInteriorForce3D) { check_uniform_state_at_rest<3>(); }

TEST(FluidStress, TraceFactorIsTheDimension) {
  Mat<2> L;
  L << 1.0, 2.0, -0.5, 3.0;
  const Mat<2> s2 = fluid_stress<2>(10.0, L, 0.5);
  EXPECT_NEAR(s2.trace(), -20.0, 1e-13);  // deviator traceless in 2D
  EXPECT_NEAR(s2(0, 1), 0.5 * (2.0 - 0.5), 1e-14);
  EXPECT_NEAR(s2(0, 0), -10.0 + 2 * 0.5 * (1.0 - 2.0), 1e-13);
  Mat<3> L3 = Mat<3>::Identity() * 2.0;
  EXPECT_LT((fluid_stress<3>(1.0, L3, 7.0) + Mat<3>::Identity()).norm(), 1e-13);
}

template <int D>
void check_artificial_viscosity() {
  const double dx = 0.1;
  const std::size_t n = D == 2 ? 500 : 800;
  FluidPoints<D> pts = random_cloud<D>(n, D == 2 ? 2.0 : 0.9, dx, 5 + D);
  Kernels<D> k(fluid(), dx);
  k.run(pts);
  std::vector<Vec<D>> f(n, Vec<D>::Zero());
  add_artificial_viscosity<D>(pts, k.family(), k.omega, k.m, k.m.horizon(dx), k.fields, f);
  Vec<D> total = Vec<D>::Zero();
  double scale = 0, power = 0;
  for (std::size_t i = 0; i < n; ++i) {
    total += pts.volume[i] * f[i];
    scale += pts.volume[i] * f[i].norm();
    power += pts.volume[i] * f[i].dot(pts.velocity[i]);
  }
  EXPECT_GT(scale, 0);
  EXPECT_LT(total.norm(), 1e-12 * scale);
  EXPECT_LT(power, 0);  // dissipative
  // One explicit step of the AV force alone: kinetic energy does not rise.
  double ke0 = 0, ke1 = 0, amax = 0;
  for (std::size_t i = 0; i < n; ++i) amax = std::max(amax, f[i].norm() / pts.density[i]);
  const double dt = 1e-3 * 1.0 / amax;  // |dv| <= 1e-3 |v|_typical
  for (std::size_t i = 0; i < n; ++i) {
    ke0 += 0.5 * pts.mass[i] * pts.velocity[i].squaredNorm();
    const Vec<D> v1 = pts.velocity[i] + dt * f[i] / pts.density[i];
    ke1 += 0.5 * pts.mass[i] * v1.squaredNorm();
  }
  EXPECT_LT(ke1, ke0);
  // A uniform expansion (every bond separating) gets no artificial viscosity.
  for (std::size_t i = 0; i < n; ++i) pts.velocity[i] = 0.5 * pts.position[i];
  std::vector<Vec<D>> g(n, Vec<D>::Zero());
  add_artificial_viscosity<D>(pts, k.family(), k.omega, k.m, k.m.horizon(dx), k.fields, g);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(g[i].norm(), 0.0);
  for (std::size_t i = 0; i < n; ++i) EXPECT_GT(k.fields.av_phi[i], 0);
  // A uniform compression: every bond approaching, forces push points apart (work < 0).
  for (std::size_t i = 0; i < n; ++i) pts.velocity[i] = -0.5 * pts.position[i];
  add_artificial_viscosity<D>(pts, k.family(), k.omega, k.m, k.m.horizon(dx), k.fields, g);
  double work = 0;
  for (std::size_t i = 0; i < n; ++i) work += pts.volume[i] * g[i].dot(pts.velocity[i]);
  EXPECT_LT(work, 0);
}

TEST(FluidArtificialViscosity, ConservesMomentumAndDissipates2D) {
  check_artificial_viscosity<2>();
}
TEST(FluidArtificialViscosity, ConservesMomentumAndDissipates3D) {
  check_artificial_viscosity<3>();
}

template <int D>
void check_shifting() {
  const int side = D == 2 ? 15 : 11;
  const double dx = 0.1, dt = 1e-3;
  FluidPoints<D> pts = lattice_block<D>(side, dx, 0.0, 1);
  Kernels<D> k(fluid(), dx);
  k.run(pts);
  compute_shift<D>(pts, k.family(), k.m, dx, dt, k.m.v_max, k.fields);
  const double unit = k.m.C_PST * k.m.v_max * dt;  // the shift per unit of the sum
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec<D>& s = k.fields.shift[i];
    EXPECT_LE(s.norm(), k.m.shift_cap * dx * (1 + 1e-12));
    if (deep_inside<D>(static_cast<long>(i), side, 3)) {
      EXPECT_LT(s.norm(), 1e-12 * unit) << i;
    } else if (pts.flags[i] & kFluidSurface) {
      // Surface points: only the tangential part (normal along the support gradient).
      const Vec<D> nrm = k.fields.support_grad[i].normalized();
      EXPECT_LT(std::abs(s.dot(nrm)), 1e-12 * unit) << i;
    }
  }
  // A point moved off its site is pushed back toward it.
  Eigen::Matrix<long, D, 1> c = Eigen::Matrix<long, D, 1>::Constant(side / 2);
  const long mid = site<D>(c, side);
  Vec<D> offset = Vec<D>::Zero();
  offset[0] = 0.15 * dx;
  offset[D - 1] += -0.1 * dx;
  pts.position[mid] += offset;
  k.run(pts);
  compute_shift<D>(pts, k.family(), k.m, dx, dt, k.m.v_max, k.fields);
  const Vec<D> back = k.fields.shift[mid];
  EXPECT_LT(back.dot(offset), -0.5 * back.norm() * offset.norm());  // within 60 degrees
  EXPECT_GT(back.norm(), 0.1 * unit);
  // A big dt hits the cap.
  compute_shift<D>(pts, k.family(), k.m, dx, 1e3, k.m.v_max, k.fields);
  EXPECT_NEAR(k.fields.shift[mid].norm(), k.m.shift_cap * dx, 1e-12 * dx);
  // Prescribed points do not move.
  pts.flags[mid] |= kFluidPrescribed;
  compute_shift<D>(pts, k.family(), k.m, dx, dt, k.m.v_max, k.fields);
  EXPECT_EQ(k.fields.shift[mid].norm(), 0.0);
}

TEST(FluidShifting, UniformLatticeStaysAndOffsetPointReturns2D) { check_shifting<2>(); }
TEST(FluidShifting, UniformLatticeStaysAndOffsetPointReturns3D) { check_shifting<3>(); }

template <int D>
void check_taylor_correction() {
  // Linear fields stay exact at the interior points after the move.
  const int side = D == 2 ? 15 : 11;
  const double dx = 0.1;
  FluidPoints<D> pts = lattice_block<D>(side, dx, 0.15, 9);
  Mat<D> G;
  Vec<D> v0, grad;
  for (int r = 0; r < D; ++r) {
    v0[r] = 0.1 * (r + 1);
    grad[r] = 3.0 - r;
    for (int c = 0; c < D; ++c) G(r, c) = 0.4 * std::cos(2.0 * r - c);
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pts.velocity[i] = v0 + G * pts.position[i];
    pts.density[i] = kRho0 + grad.dot(pts.position[i]);
  }
  pts.update_volumes();
  Kernels<D> k(fluid(), dx);
  k.run(pts);
  compute_shift<D>(pts, k.family(), k.m, dx, 0.05, k.m.v_max, k.fields);
  apply_shift<D>(pts, k.fields);
  double moved = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!deep_inside<D>(static_cast<long>(i), side, 4)) continue;
    moved = std::max(moved, k.fields.shift[i].norm());
    const Vec<D> v_exact = v0 + G * pts.position[i];
    EXPECT_LT((pts.velocity[i] - v_exact).norm(), 1e-12) << i;
    EXPECT_NEAR(pts.density[i], kRho0 + grad.dot(pts.position[i]), 1e-10) << i;
    EXPECT_NEAR(pts.volume[i], pts.mass[i] / pts.density[i], 1e-15);
  }
  EXPECT_GT(moved, 1e-3 * dx);
}

TEST(FluidShifting, TaylorCorrectionExactForLinearFields2D) { check_taylor_correction<2>(); }
TEST(FluidShifting, TaylorCorrectionExactForLinearFields3D) { check_taylor_correction<3>(); }

TEST(FluidTimeStep, TheSmallestOfTheThreeLimits) {
  FluidMaterial m;
  m.c0 = 1500;
  m.rho0 = 998;
  m.mu = 1e-3;
  m.cfl = 0.2;
  const double dx = 5e-3;
  EXPECT_DOUBLE_EQ(fluid_time_step(m, dx, 2.38, 0), 0.2 * dx / (1500 + 2.38));
  m.mu = 1e5;  // viscous limit
  EXPECT_DOUBLE_EQ(fluid_time_step(m, dx, 2.38, 0), 0.125 * dx * dx * 998 / 1e5);
  m.mu = 0;
  EXPECT_DOUBLE_EQ(fluid_time_step(m, dx, 2.38, 1e11), 0.3 * std::sqrt(dx / 1e11));
  FluidPoints<2> pts;
  pts.resize(2);
  pts.density = {1000, 500};
  pts.velocity = {Vec<2>(3, 4), Vec<2>(0, 1)};
  EXPECT_DOUBLE_EQ(max_speed<2>(pts), 5.0);
  EXPECT_DOUBLE_EQ(max_acceleration<2>(pts, {Vec<2>(1000, 0), Vec<2>(0, 1500)}), 3.0);
}

}  // namespace
}  // namespace perifrac
