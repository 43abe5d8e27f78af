#include "perifrac/solid/material_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "perifrac/solid/toughness_calibration.hpp"

namespace perifrac {

namespace {
constexpr double kPi = std::numbers::pi;

// Area (2D, per unit thickness, times thickness) or volume measure of a shell at radius r.
double shell_measure(double r, int dimension, double thickness) {
  return dimension == 3 ? 4.0 * kPi * r * r : 2.0 * kPi * r * thickness;
}
}  // namespace

MaterialLaw make_material_law(const MaterialSpec& spec, int dimension, double horizon,
                              double thickness, double horizon_factor, double lattice_angle_deg) {
  MaterialLaw law;
  law.name = spec.name;
  law.model = spec.model;
  law.influence = Influence{spec.influence.kind, spec.influence.alpha, horizon};
  law.density = spec.density;
  law.bulk_modulus = spec.bulk_modulus;
  law.shear_modulus = spec.shear_modulus;
  law.youngs_modulus = spec.youngs_modulus;
  law.poisson_ratio = spec.poisson_ratio;
  const double mu = spec.shear_modulus;
  const Influence omega = law.influence;
  const double t = dimension == 2 ? thickness : 1.0;

  law.weighted_volume_continuum = integrate_radial(
      [&](double r) { return omega(r) * r * r * shell_measure(r, dimension, t); }, horizon);
  if (dimension == 3) {
    law.dilatation_factor = 3;
    law.dilatation_modulus = spec.bulk_modulus;
    law.lps_a = 3 * spec.bulk_modulus - 5 * mu;
    law.lps_b = 15 * mu;
  } else {
    law.dilatation_factor = 2;
    law.dilatation_modulus = spec.bulk_modulus + mu / 3.0;  // plane strain kappa2 = lambda + mu
    law.lps_a = 2 * (law.dilatation_modulus - 2 * mu);
    law.lps_b = 8 * mu;
  }
  // PMB: isotropic expansion at stretch s stores (1/4) c s^2 int omega r dV per unit volume,
  // which must equal the continuum (9/2) K s^2 (3D) or 2 kappa2 s^2 (2D plane strain).
  const double first_moment = integrate_radial(
      [&](double r) { return omega(r) * r * shell_measure(r, dimension, t); }, horizon);
  const double continuum = dimension == 3 ? 4.5 * spec.bulk_modulus : 2.0 * law.dilatation_modulus;
  law.pmb_c = 4.0 * continuum / first_moment;
  law.stress_law.kind = StressLawKind::linear_elastic;
  law.stress_law.lambda = spec.bulk_modulus - 2.0 * mu / 3.0;
  law.stress_law.mu = mu;
  law.stabilization = spec.model == SolidModel::correspondence ? spec.stabilization : 0.0;

  switch (spec.fracture.kind) {
    case FractureSpec::Kind::none:
      law.critical_stretch = 0;
      break;
    case FractureSpec::Kind::critical_stretch:
      law.critical_stretch = spec.fracture.value;
      break;
    case FractureSpec::Kind::energy:
      law.fracture_energy = spec.fracture.value;
      break;
    case FractureSpec::Kind::toughness: {
      const double nu = spec.poisson_ratio;
      law.fracture_energy =
          spec.fracture.value * spec.fracture.value * (1 - nu * nu) / spec.youngs_modulus;
      break;
    }
  }
  if (law.fracture_energy > 0)
    law.critical_stretch = critical_stretch_from_energy(law, dimension, horizon, law.fracture_energy);
  law.critical_stretch_raw = law.critical_stretch;
  if (law.fracture_energy > 0 && spec.fracture.calibration == FractureSpec::Calibration::lattice) {
    const ToughnessRatio beta = lattice_toughness_ratio(
        toughness_query(spec, dimension, horizon_factor, lattice_angle_deg));
    if (!beta.error.empty()) throw std::invalid_argument(beta.error);
    law.toughness_ratio = beta.ratio;
    law.toughness_calibrated = true;
    law.critical_stretch = law.critical_stretch_raw / beta.ratio;
  }
  if (spec.fracture.law == FractureSpec::Law::bilinear && law.critical_stretch > 0) {
    // The work of a bond along 0 -> s_0 -> s_1 is (c/2) s_0 s_1, the brittle bond's (c/2) s_c^2.
    const double root = std::sqrt(spec.fracture.softening_ratio);
    law.softening_onset = law.critical_stretch / root;
    law.critical_stretch *= root;
  }
  return law;
}

namespace {
// LPS only: ratio of the dilatation part to the pair part of the separation work.
//
// The LPS energy density can be written exactly as a pair part plus a point part,
//   W_i = (B / 2m) sum_j omega e^2 V_j + C theta_i^2,   C = A / (2 d)
// (3D: C = (K - 5 mu/3) / 2, 2D plane strain: C = kappa2 / 2 - mu; d = 3 or 2),
// using sum_j omega |xi| e V_j = m theta / d. The pair part is what the energy
// argument in critical_stretch_from_energy sums; C vanishes at nu = 1/4 (where LPS
// is pairwise) but not otherwise: separating at nu = 0.33 needs about 10 % more
// work than the pair part, at nu = 0.4 a third more.
//
// The point part depends on the order in which bonds break, so it is worked out
// for the separation of two rigid halves by an opening Delta across the plane:
// a crossing bond xi (normal component x > 0) has stretch Delta x / r^2 and breaks
// at Delta = s_c k, k = r^2 / x; a point at distance a from the plane has
//   theta(Delta) = (d/m) Delta S_a(Delta),  S_a = sum over its intact crossing bonds of omega x V.
// Its energy C theta^2 is released in steps as bonds break; the total is
//   C (d/m)^2 s_c^2 int_0^inf 2 lambda S_a(lambda)^2 dlambda
//   = C (d/m)^2 s_c^2 sum_{xi, xi'} omega x omega' x' min(k, k')^2   (bonds with x, x' > a),
// and integrating over a (both sides of the plane) gives, per unit area,
//   2 C (d/m)^2 s_c^2 J4,  J4 = int int omega x omega' x' min(x, x') min(k, k')^2 dV dV'.
// The pair part is (B/m) s_c^2 J2 with J2 = int omega x r^2 dV (x > 0), so the
// ratio is 2 C d^2 J4 / (m B J2) with continuum m, independent of the horizon and,
// in 2D, of the thickness. (Measured with rigidly driven halves on the lattice the
// ratio agrees with this integral to about 1 %; tests/verification/test_fracture_energy.cpp.)
double lps_dilatation_ratio(const MaterialLaw& law, int dimension) {
  const double c_theta = law.lps_a / (2.0 * law.dilatation_factor);
  if (c_theta == 0) return 0.0;
  // Midpoint grid over the half family (horizon 1): r, and the angle (2D) or the
  // direction cosine (3D) to the normal. 40 x 40 is converged to 1e-4.
  constexpr int n = 40;
  const double horizon = 1.0;
  const Influence omega{law.influence.kind, law.influence.alpha, horizon};
  std::vector<double> x, k, w;
  double m = 0, j2 = 0;
  for (int a = 0; a < n; ++a) {
    const double r = (a + 0.5) / n;
    for (int b = 0; b < n; ++b) {
      double cosine = 0, measure = 0;
      if (dimension == 3) {
        cosine = (b + 0.5) / n;
        measure = 2.0 * kPi * r * r / (n * n);  // dV = 2 pi r^2 dr dcos
      } else {
        cosine = std::cos(-0.5 * kPi + (b + 0.5) * kPi / n);
        measure = r * kPi / (n * n);  // dA = r dr dphi
      }
      const double xn = r * cosine;
      x.push_back(xn);
      k.push_back(r * r / xn);
      w.push_back(omega(r) * xn * measure);
      j2 += omega(r) * xn * r * r * measure;
      m += 2.0 * omega(r) * r * r * measure;  // both halves of the family
    }
  }
  double j4 = 0;
  for (std::size_t p = 0; p < w.size(); ++p)
    for (std::size_t q = 0; q < w.size(); ++q) {
      const double kk = std::min(k[p], k[q]);
      j4 += w[p] * w[q] * std::min(x[p], x[q]) * kk * kk;
    }
  const double d = law.dilatation_factor;
  return 2.0 * c_theta * d * d * j4 / (m * law.lps_b * j2);
}
}  // namespace

double critical_stretch_from_energy(const MaterialLaw& law, int dimension, double horizon,
                                    double fracture_energy) {
  // Energy of one bond pair (per V_i V_j) at unit stretch:
  //   PMB: c omega r / 2;  LPS: (B / m) omega r^2, the pair part of the exact split
  //   W_i = (B / 2m) sum omega e^2 V + C theta_i^2 (the point part is added below).
  // Pairs crossing a unit area at separation r, integrated over the offset z:
  //   3D: int_0^r 2 pi r^2 (1 - z/r) dz = pi r^3;   2D: int_0^r 2 r acos(z/r) dz = 2 r^2.
  // Thickness cancels in 2D (c and 1/m carry 1/thickness, the pair count thickness).
  const Influence& omega = law.influence;
  auto pair_energy = [&](double r) {
    if (law.model == SolidModel::pmb) return 0.5 * law.pmb_c * omega(r) * r;
    return law.lps_b / law.weighted_volume_continuum * omega(r) * r * r;  // LPS, correspondence
  };
  double per_area = 0;
  if (dimension == 3) {
    per_area = integrate_radial([&](double r) { return kPi * r * r * r * pair_energy(r); }, horizon);
  } else {
    // Pairs per unit crack area carry one factor of thickness (recovered from m).
    const double thickness_factor =
        law.weighted_volume_continuum /
        integrate_radial([&](double r) { return omega(r) * r * r * 2.0 * kPi * r; }, horizon);
    per_area = thickness_factor *
               integrate_radial([&](double r) { return 2.0 * r * r * pair_energy(r); }, horizon);
  }
  // LPS away from nu = 1/4: add the dilatation part of the work (see lps_dilatation_ratio).
  // Correspondence uses the LPS calibration: both reproduce the same continuum elasticity.
  if (law.model != SolidModel::pmb) per_area *= 1.0 + lps_dilatation_ratio(law, dimension);
  return std::sqrt(fracture_energy / per_area);
}

}  // namespace perifrac
