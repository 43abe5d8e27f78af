#pragma once
// Shared machinery of the patch tests: impose a homogeneous deformation on a
// block and measure interior points' force, dilatation and energy against
// linear elasticity.
#include <cmath>
#include <string>

#include "case_builder.hpp"
#include "perifrac/app/simulation.hpp"

namespace perifrac::testing {

enum class Deformation { isotropic, uniaxial_axis, uniaxial_45, shear_axis, shear_45 };

inline const char* name_of(Deformation d) {
  switch (d) {
    case Deformation::isotropic: return "isotropic";
    case Deformation::uniaxial_axis: return "uniaxial_axis";
    case Deformation::uniaxial_45: return "uniaxial_45";
    case Deformation::shear_axis: return "shear_axis";
    case Deformation::shear_45: return "shear_45";
  }
  return "?";
}

// Small symmetric displacement gradient of magnitude `strain`.
template <int D>
Mat<D> displacement_gradient(Deformation kind, double strain) {
  Mat<D> h = Mat<D>::Zero();
  Vec<D> n = Vec<D>::Zero(), t = Vec<D>::Zero();
  n[0] = n[1] = std::sqrt(0.5);
  t[0] = -std::sqrt(0.5);
  t[1] = std::sqrt(0.5);
  switch (kind) {
    case Deformation::isotropic: h = strain * Mat<D>::Identity(); break;
    case Deformation::uniaxial_axis: h(0, 0) = strain; break;
    case Deformation::uniaxial_45: h = strain * n * n.transpose(); break;
    case Deformation::shear_axis: h(0, 1) = h(1, 0) = strain; break;
    case Deformation::shear_45: h = strain * (n * t.transpose() + t * n.transpose()); break;
  }
  return h;
}

struct PatchResult {
  double max_force_ratio = 0;         // max interior |f| / (E strain / dx)
  double max_dilatation_error = 0;    // max |theta - tr H| / |strain|
  double energy_ratio = 0;            // mean interior W / W_continuum
  double deviatoric_ratio = 0;        // mean interior (W - W_vol) / W_dev,continuum
  long interior = 0;
};

template <int D>
PatchResult run_patch(const CaseSpec& spec, const Mat<D>& h) {
  Simulation<D> sim(spec);
  auto& p = sim.points();
  Vec<D> centre = Vec<D>::Zero();
  for (const auto& x : p.reference) centre += x;
  centre /= static_cast<double>(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    p.position[i] = p.reference[i] + h * (p.reference[i] - centre);
  sim.compute_forces(false);
  const std::vector<double> w = sim.strain_energy_density();

  const MaterialLaw& law = sim.laws().front();
  const double mu = law.shear_modulus;
  const double kd = law.dilatation_modulus;
  const double trace = h.trace();
  const Mat<D> dev = h - (trace / D) * Mat<D>::Identity();
  const double w_vol = 0.5 * kd * trace * trace;
  const double w_dev = mu * (dev.array() * dev.array()).sum();
  const double strain = h.cwiseAbs().maxCoeff();
  const double force_scale = law.youngs_modulus * strain / spec.spacing;

  // Interior: the whole horizon (plus one cell for partial volumes) inside the block.
  Vec<D> lo = p.reference.front(), hi = p.reference.front();
  for (const auto& x : p.reference) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  // A point's energy needs its own family complete; its force also its partners'.
  const double margin = spec.horizon() + 2.01 * spec.spacing;
  const double force_margin = 2 * spec.horizon() + 2.01 * spec.spacing;
  PatchResult result;
  double w_sum = 0, wdev_sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool inside = true;
    for (int d = 0; d < D; ++d)
      inside = inside && p.reference[i][d] - lo[d] >= margin && hi[d] - p.reference[i][d] >= margin;
    if (!inside) continue;
    ++result.interior;
    bool force_inside = true;
    for (int d = 0; d < D; ++d)
      force_inside = force_inside && p.reference[i][d] - lo[d] >= force_margin &&
                     hi[d] - p.reference[i][d] >= force_margin;
    if (force_inside)
      result.max_force_ratio = std::max(result.max_force_ratio, p.internal_force[i].norm() / force_scale);
    result.max_dilatation_error =
        std::max(result.max_dilatation_error, std::abs(p.dilatation[i] - trace) / strain);
    w_sum += w[i];
    wdev_sum += w[i] - 0.5 * kd * p.dilatation[i] * p.dilatation[i];
  }
  const double count = static_cast<double>(result.interior);
  result.energy_ratio = (w_sum / count) / (w_vol + w_dev);
  result.deviatoric_ratio = w_dev > 0 ? (wdev_sum / count) / w_dev : 1.0;
  return result;
}

}  // namespace perifrac::testing
