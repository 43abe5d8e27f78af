#pragma once
// A material reduced to the constants the bond loops need. Derived once from the
// case (elastic constants, influence function, dimension, horizon, fracture
// criterion); the loops never see the case.
#include <string>

#include "perifrac/spec/case_spec.hpp"
#include "perifrac/solid/influence.hpp"
#include "perifrac/solid/stress_law.hpp"

namespace perifrac {

struct MaterialLaw {
  std::string name;
  SolidModel model = SolidModel::lps;
  Influence influence;
  double density = 0;
  double bulk_modulus = 0;    // 3D K
  double shear_modulus = 0;   // mu
  double youngs_modulus = 0;
  double poisson_ratio = 0;
  // LPS scalar-state coefficients, with t = (omega/m) [A theta |xi| + B e]:
  //   3D: A = 3K - 5 mu, B = 15 mu;  2D plane strain: A = 2 (kappa2 - 2 mu), B = 8 mu.
  double lps_a = 0;
  double lps_b = 0;
  double dilatation_factor = 3;  // theta = (factor/m) sum omega |xi| e V  (3 in 3D, 2 in 2D)
  double dilatation_modulus = 0; // K (3D) or kappa2 = lambda + mu (2D plane strain)
  // PMB micromodulus per unit influence, f = c omega s; calibrated so that an
  // isotropic expansion stores the continuum energy.
  double pmb_c = 0;
  double weighted_volume_continuum = 0;  // m of a full horizon (for the stretch calibration)
  double fracture_energy = 0;            // G_c, 0 when given as s_c or unbreakable
  double critical_stretch = 0;           // s_c in use; <= 0 means bonds never break
  // The energy argument's s_c and the lattice ratio beta it was divided by
  // (fracture_calibration: lattice; beta = 1 otherwise). critical_stretch = raw / beta.
  double critical_stretch_raw = 0;
  double toughness_ratio = 1;
  bool toughness_calibrated = false;
  // fracture_law: bilinear: the stretch s_0 where a bond starts to soften (0: brittle).
  // critical_stretch is then s_1, where it breaks; s_0 s_1 = the brittle s_c squared.
  double softening_onset = 0;
  bool softens() const { return softening_onset > 0 && critical_stretch > 0; }
  // Correspondence: the classical stress law and the coefficient G_s of the
  // zero-energy-mode control (docs/models.md, "Correspondence").
  StressLaw stress_law;
  double stabilization = 0;
};

// dimension 2 = plane strain with the given thickness (volumes are area x thickness).
// horizon_factor (delta / dx) and lattice_angle_deg select the lattice calibration of s_c.
// Throws std::invalid_argument for a calibration outside the table (the reader rejects
// such a case first, with its place in the file).
MaterialLaw make_material_law(const MaterialSpec& spec, int dimension, double horizon,
                              double thickness, double horizon_factor, double lattice_angle_deg);

// Critical stretch from a fracture energy by the energy argument: the work to
// break every bond crossing a unit area at stretch s_c equals G_c (see docs/models.md).
double critical_stretch_from_energy(const MaterialLaw& law, int dimension, double horizon,
                                    double fracture_energy);

// Radial integral  int_0^delta f(r) dr  by composite Simpson (f smooth on (0, delta]).
template <typename F>
double integrate_radial(F&& f, double horizon, int intervals = 4000) {
  const double h = horizon / intervals;
  double sum = 0;
  for (int k = 0; k <= intervals; ++k) {
    const double r = k == 0 ? 1e-12 * horizon : k * h;
    const double weight = (k == 0 || k == intervals) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    sum += weight * f(r);
  }
  return sum * h / 3.0;
}

}  // namespace perifrac
