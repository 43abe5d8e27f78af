#pragma once
// The prototype microelastic brittle solid (PMB, Silling & Askari 2005; docs/models.md):
// the law alone, per point and per bond; the loops are shared with LPS (solid_forces.cpp).
//   f_i = sum_j c omega s Y/|Y| V_j,  s = e / |xi|
// The dilatation is computed as for LPS (an output only; PMB's force does not use it).
#include "perifrac/solid/material_law.hpp"

namespace perifrac::pmb {

struct PointState {
  double dilatation = 0;
  double coeff_a = 0;  // unused by PMB (0); kept so mixed LPS-PMB families read a value
  double coeff_b = 0;  // c, the micromodulus
};

inline PointState point_state(const MaterialLaw& law, double theta_sum, double m) {
  PointState s;
  s.dilatation = m > 0 ? law.dilatation_factor * theta_sum / m : 0.0;
  s.coeff_a = 0;
  s.coeff_b = law.pmb_c;
  return s;
}

// The pair force density's scalar c omega e / |xi| (b_i = c of point i).
inline double bond_force(double w, double r0, double e, double b_i) { return b_i * w * e / r0; }

inline double bond_stiffness(const MaterialLaw& law, double w, double r0) {
  return law.pmb_c * w / r0;
}

// The bond's share of the strain energy density, c omega e^2 / (4 |xi|) V_j counted at
// each end (the caller multiplies by V_j).
inline double bond_energy(const MaterialLaw& law, double w, double r0, double e) {
  return 0.25 * law.pmb_c * w * e * e / r0;
}

}  // namespace perifrac::pmb
