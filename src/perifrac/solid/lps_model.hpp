#pragma once
// The linear peridynamic solid (LPS, Silling et al. 2007; paper Eqs. 5-9, docs/models.md):
// the law alone, per point and per bond. The loops that call it (solid_forces.cpp) are
// shared with PMB; a new ordinary state-based model is a file like this one plus a case in
// SolidForces' dispatch (see docs/architecture.md, "Adding a solid model").
//   theta_i = (factor / m_i) sum_j omega |xi| e V_j
//   t_ij    = omega [(A theta_i / m_i) |xi| + (B / m_i) e]
//   f_i     = sum_j (t_ij + t_ji) Y/|Y| V_j
#include <cmath>

#include "perifrac/solid/material_law.hpp"

namespace perifrac::lps {

// The per-point coefficients of the force state, from the dilatation sum of pass 1.
struct PointState {
  double dilatation = 0;
  double coeff_a = 0;  // A theta / m
  double coeff_b = 0;  // B / m
};

inline PointState point_state(const MaterialLaw& law, double theta_sum, double m) {
  PointState s;
  const double theta = m > 0 ? law.dilatation_factor * theta_sum / m : 0.0;
  s.dilatation = theta;
  s.coeff_a = m > 0 ? law.lps_a * theta / m : 0.0;
  s.coeff_b = m > 0 ? law.lps_b / m : 0.0;
  return s;
}

// t_ij + t_ji along the bond (w = omega beta, r0 = |xi|, e the extension).
inline double bond_force(double w, double r0, double e, double a_i, double a_j, double b_i,
                         double b_j) {
  return w * ((a_i + a_j) * r0 + (b_i + b_j) * e);
}

// The bond's stiffness d(t_ij + t_ji)/de, including the dilatation coupling (stable step).
inline double bond_stiffness(const MaterialLaw& law_i, const MaterialLaw& law_j, double w,
                             double m_i, double m_j) {
  return w * (law_i.lps_b / m_i + law_j.lps_b / m_j +
              std::abs(law_i.lps_a) * law_i.dilatation_factor / m_i);
}

// Strain energy density: a bond's share of the deviatoric sum, and the point's total.
inline double bond_energy_term(const MaterialLaw& law, double w, double r0, double e,
                               double theta) {
  const double ed = e - theta * r0 / law.dilatation_factor;
  return w * ed * ed;
}
inline double energy_density(const MaterialLaw& law, double deviatoric_sum, double theta,
                             double m) {
  return m > 0 ? 0.5 * law.dilatation_modulus * theta * theta + 0.5 * law.lps_b / m * deviatoric_sum
               : 0.0;
}

}  // namespace perifrac::lps
