// The quasi-static path: adaptive dynamic relaxation against closed-form elastostatics,
// the face pressure's resultant, and the aperture sampler.
#include <gtest/gtest.h>

#include <cmath>

#include "case_builder.hpp"
#include "perifrac/app/aperture_output.hpp"
#include "perifrac/app/simulation.hpp"

namespace perifrac::testing {
namespace {

BoundarySpec face_pressure(double p, const Vec3& a, const Vec3& b, const Vec3& normal) {
  BoundarySpec bc;
  bc.name = "face";
  bc.pressure = p;
  bc.face_a = a;
  bc.face_b = b;
  bc.face_normal = normal;
  return bc;
}

// Relaxes until the relative residual is at most `tolerance`; returns the iterations
// (or -1 past `limit`).
long relax(Simulation<2>& sim, double tolerance, long limit) {
  sim.initialise();
  const double initial = sim.residual().force_norm;
  while (relative_residual(sim.residual(), initial) > tolerance) {
    if (sim.step_index() >= limit) return -1;
    sim.relax_step();
  }
  return sim.step_index();
}

// A bar 60 x 8 cells compressed by a pressure p on its right end, with symmetry planes
// (mirror layers) at x = 0 and on both lateral faces: a state of uniaxial strain, whose
// closed form is u_x = -p x / M, M = lambda + 2 mu (plane strain). The interior strain
// must match within the lattice error of omega = 1 (its deviatoric energy is 1.9 % high
// along the axes, a third of the uniaxial-strain energy at nu = 1/4: about 0.6 %).
TEST(StaticSolver, UniaxialStrainBarMatchesTheClosedForm) {
  const double dx = 1e-3, p = 1e6;
  const int length = 60, width = 8;
  CaseSpec spec = block_case(2, Eigen::Vector3i(length, width, 0), dx, SolidModel::lps,
                             InfluenceKind::constant, 0.25);
  spec.time.solver = SolverKind::static_relaxation;
  spec.time.steps.reset();
  for (auto [axis, position] : {std::pair{0, 0.0}, {1, 0.0}, {1, width * dx}}) {
    SymmetryPlaneSpec plane;
    plane.axis = axis;
    plane.position = position;
    spec.symmetry_planes.push_back(plane);
  }
  const double l = length * dx;
  spec.boundaries.push_back(face_pressure(p, Vec3(l, 0, 0), Vec3(l, width * dx, 0), Vec3(-1, 0, 0)));
  Simulation<2> sim(spec);
  const long iterations = relax(sim, 1e-8, 50000);
  ASSERT_GT(iterations, 0) << "did not converge";
  const MaterialLaw& law = sim.laws().front();
  const double modulus = law.bulk_modulus + 4.0 / 3.0 * law.shear_modulus;
  const double expected = -p / modulus;
  // Least-squares slope of u_x against X over the points farther than 2 delta from the
  // loaded (free) end, whose truncated families make the last layers softer.
  double sx = 0, su = 0, sxx = 0, sxu = 0, count = 0;
  const auto& pts = sim.points();
  for (std::size_t i = 0; i < sim.real_points(); ++i) {
    const double x = pts.reference[i][0];
    if (x > l - 2 * spec.horizon()) continue;
    const double u = pts.position[i][0] - x;
    sx += x, su += u, sxx += x * x, sxu += x * u, count += 1;
    EXPECT_NEAR(pts.position[i][1] - pts.reference[i][1], 0.0, 1e-3 * std::abs(expected) * l);
  }
  const double slope = (count * sxu - sx * su) / (count * sxx - sx * sx);
  EXPECT_NEAR(slope / expected, 1.0, 0.015) << "iterations " << iterations;
  // The mirror plane at x = 0 holds the bar without any fixed point: u_x(0) = 0.
  EXPECT_NEAR(su / count - slope * sx / count, 0.0, 0.01 * std::abs(expected) * l);
}

// A tighter tolerance costs iterations and brings the end displacement closer to its
// converged value: the criterion is what stops the iteration.
TEST(StaticSolver, TighterToleranceGivesSmallerError) {
  auto run = [](double tolerance, double& tip) {
    CaseSpec spec = block_case(2, Eigen::Vector3i(40, 6, 0), 1e-3, SolidModel::lps,
                               InfluenceKind::gaussian, 0.2);
    spec.time.solver = SolverKind::static_relaxation;
    spec.time.steps.reset();
    SymmetryPlaneSpec plane;
    plane.axis = 0;
    spec.symmetry_planes.push_back(plane);
    spec.boundaries.push_back(face_pressure(-2e6, Vec3(0.04, 0, 0), Vec3(0.04, 0.006, 0), Vec3(-1, 0, 0)));
    Simulation<2> sim(spec);
    const long iterations = relax(sim, tolerance, 100000);
    tip = 0;
    for (std::size_t i = 0; i < sim.real_points(); ++i)
      tip = std::max(tip, sim.points().position[i][0] - sim.points().reference[i][0]);
    return iterations;
  };
  double loose = 0, tight = 0, reference = 0;
  const long n_loose = run(1e-3, loose), n_tight = run(1e-6, tight), n_ref = run(1e-10, reference);
  ASSERT_GT(n_loose, 0);
  ASSERT_GT(n_tight, n_loose);
  ASSERT_GT(n_ref, n_tight);
  EXPECT_GT(reference, 0);  // a tension pulls the end out
  EXPECT_LT(std::abs(tight - reference), std::abs(loose - reference));
  EXPECT_LT(std::abs(tight - reference), 1e-4 * reference);
}

// The face pressure's resultant is p x length x thickness along the normal, on any lattice.
TEST(FacePressure, ResultantIsPressureTimesArea) {
  for (const double angle : {0.0, 30.0}) {
    CaseSpec spec = block_case(2, Eigen::Vector3i(40, 40, 0), 1e-3, SolidModel::lps,
                               InfluenceKind::gaussian, 0.2, 3.0, angle);
    spec.thickness = 0.5;
    spec.bodies[0].region = box_region(Vec3(0, 0, 0), Vec3(0.04, 0.04, 0));
    const double p = 3e6, length = 0.0237;
    const Vec3 a(0.005, 0.02, 0), b(0.005 + length, 0.02, 0);
    spec.boundaries.push_back(face_pressure(p, a, b, Vec3(0, 2, 0)));  // normal of any length
    Simulation<2> sim(spec);
    sim.initialise();
    Vec<2> total = Vec<2>::Zero();
    const auto& pts = sim.points();
    for (std::size_t i = 0; i < sim.real_points(); ++i)
      total += (pts.force[i] - pts.internal_force[i]) * pts.volume[i];
    EXPECT_NEAR(total[1], p * length * spec.thickness, 1e-9 * p * length) << "angle " << angle;
    EXPECT_NEAR(total[0], 0.0, 1e-9 * p * length) << "angle " << angle;
    // Only the layer within one spacing above the face is loaded.
    const auto& loaded = sim.boundaries().boundaries()[0].points;
    for (Index i : loaded) {
      EXPECT_GT(pts.reference[i][1], 0.02);
      EXPECT_LE(pts.reference[i][1], 0.02 + 1e-3 * (1 + 1e-9));
    }
    if (angle == 0.0) {
      EXPECT_EQ(loaded.size(), 24u);  // cells [5, 29) along x: 23.7 cells hold 24 centres
      EXPECT_NEAR(sim.boundaries().boundaries()[0].body_force[1], p * length / (24 * 1e-3 * 1e-3), 1e-6);
    }
  }
}

// The aperture sampler interpolates a linear opening exactly, one- and two-sided.
TEST(Aperture, InterpolatesTheLayerDisplacement) {
  CaseSpec spec = block_case(2, Eigen::Vector3i(20, 20, 0), 0.1, SolidModel::lps,
                             InfluenceKind::gaussian, 0.2);
  spec.bodies[0].region = box_region(Vec3(0, -1, 0), Vec3(2, 1, 0));
  Simulation<2> sim(spec);
  auto& pts = sim.points();
  for (std::size_t i = 0; i < sim.real_points(); ++i) {
    const double x = pts.reference[i][0], y = pts.reference[i][1];
    const double u = 1e-3 * (1 + x);  // each face moves away from y = 0 by u
    pts.position[i][1] = y + (y > 0 ? u : -u) + (std::abs(y) > 0.1 ? 5e-3 : 0.0);
  }
  for (const bool symmetric : {true, false}) {
    ApertureSpec ap;
    ap.name = "crack";
    ap.a = Vec3(0, 0, 0);
    ap.b = Vec3(1, 0, 0);
    ap.normal = Vec3(0, 1, 0);
    ap.symmetric = symmetric;
    ap.samples = 9;
    const ApertureOutput<2> output(spec, ap, pts);
    const auto samples = output.sample(pts);
    ASSERT_EQ(samples.size(), 9u);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const double x = 0.1 * static_cast<double>(k + 1);
      EXPECT_NEAR(samples[k].at[0], x, 1e-12);
      EXPECT_NEAR(samples[k].opening, 2e-3 * (1 + x), 1e-12) << "symmetric " << symmetric;
    }
  }
}

}  // namespace
}  // namespace perifrac::testing
