#include "perifrac/solid/material_law.hpp"

#include <cmath>
#include <numbers>

namespace perifrac {

namespace {
constexpr double kPi = std::numbers::pi;

// Area (2D, per unit thickness, times thickness) or volume measure of a shell at radius r.
double shell_measure(double r, int dimension, double thickness) {
  return dimension == 3 ? 4.0 * kPi * r * r : 2.0 * kPi * r * thickness;
}
}  // namespace

MaterialLaw make_material_law(const MaterialSpec& spec, int dimension, double horizon,
                              double thickness) {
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
  return law;
}

double critical_stretch_from_energy(const MaterialLaw& law, int dimension, double horizon,
                                    double fracture_energy) {
  // Energy of one bond pair (per V_i V_j) at unit stretch:
  //   PMB: c omega r / 2;  LPS: alpha omega r^2 with alpha = B / m the deviatoric
  //   coefficient (the dilatation term is a point quantity, not a bond's).
  // Pairs crossing a unit area at separation r, integrated over the offset z:
  //   3D: int_0^r 2 pi r^2 (1 - z/r) dz = pi r^3;   2D: int_0^r 2 r acos(z/r) dz = 2 r^2.
  // Thickness cancels in 2D (c and 1/m carry 1/thickness, the pair count thickness).
  const Influence& omega = law.influence;
  auto pair_energy = [&](double r) {
    if (law.model == SolidModel::pmb) return 0.5 * law.pmb_c * omega(r) * r;
    return law.lps_b / law.weighted_volume_continuum * omega(r) * r * r;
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
  return std::sqrt(fracture_energy / per_area);
}

}  // namespace perifrac
