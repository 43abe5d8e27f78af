#include "perifrac/solid/solid_forces.hpp"

#include <algorithm>
#include <cmath>

#include "perifrac/solid/bond_breaking.hpp"
#include "perifrac/solid/lps_model.hpp"
#include "perifrac/solid/pmb_model.hpp"

namespace perifrac {

namespace {
// A softening bond's weight (fracture_law: bilinear): omega beta times the factor of its peak
// stretch. The loops call it only where law.softens(), which they test once per point.
inline double softened_weight(const MaterialLaw& law, const BondFamilies& bonds, std::int64_t k) {
  return bonds.weight[k] * softening_factor(bonds.peak_stretch[k], law.softening_onset, law.critical_stretch);
}
}  // namespace

template <int D>
long SolidForces<D>::state_pass(PointStore<D>& points, BondFamilies& bonds, bool allow_breaking) {
  const long n = static_cast<long>(points.size());
  coeff_a_.resize(n);
  coeff_b_.resize(n);
  if (damage_dirty_.size() != static_cast<std::size_t>(n)) damage_dirty_.assign(n, 1);
  const auto* y = points.position.data();
  const double* V = points.volume.data();
  const std::uint8_t* flags = points.flags.data();
  long broken = 0;
  any_correspondence_ = has_correspondence();
  prepare_bonds(bonds);
  const float* in_situ = bonds.in_situ_stretch.empty() ? nullptr : bonds.in_situ_stretch.data();

  // Bond breaking and the dilatation sum (correspondence: its own pass below).
#pragma omp parallel for schedule(static) reduction(+ : broken)
  for (long i = 0; i < n; ++i) {
    const std::int64_t begin = bonds.offset[i], end = bonds.offset[i + 1];
    if (laws_[points.material[i]].model == SolidModel::correspondence) {
      coeff_a_[i] = 0;
      coeff_b_[i] = 0;
      continue;
    }
    if (begin == end) {
      coeff_a_[i] = 0;
      coeff_b_[i] = 0;
      points.dilatation[i] = 0;
      continue;
    }
    const MaterialLaw& law = laws_[points.material[i]];
    const double s_c = allow_breaking ? law.critical_stretch : 0.0;
    const bool softening = law.softens();
    double theta_sum = 0;
    long broken_here = 0;
    for (std::int64_t k = begin; k < end; ++k) {
      if (!bonds.intact[k]) continue;
      const Index j = bonds.partner[k];
      const double r0 = bonds.length[k];
      const double e = (y[j] - y[i]).norm() - r0;
      const double e_fail = criterion_extension(e, r0, in_situ, k);
      if (bond_breaks(e_fail, r0, s_c, flags[i], flags[j])) {
        bonds.intact[k] = 0;
        ++broken_here;
        continue;
      }
      double w = bonds.weight[k];
      if (softening) {
        float& peak = bonds.peak_stretch[k];
        const double stretch = e_fail / r0;
        if (s_c > 0 && stretch > peak && !((flags[i] | flags[j]) & kNoFail)) peak = static_cast<float>(stretch);
        w = softened_weight(law, bonds, k);
      }
      theta_sum += w * r0 * e * V[j];
    }
    if (broken_here) damage_dirty_[i] = 1;
    broken += broken_here;
    const double m = points.weighted_volume[i];
    const auto store = [&](const auto& state) {
      points.dilatation[i] = state.dilatation;
      coeff_a_[i] = state.coeff_a;
      coeff_b_[i] = state.coeff_b;
    };
    if (law.model == SolidModel::lps)
      store(lps::point_state(law, theta_sum, m));
    else
      store(pmb::point_state(law, theta_sum, m));
  }

  if (any_correspondence_)
    broken += correspondence_.state_pass(points, bonds, allow_breaking, damage_dirty_);
  return broken;
}

template <int D>
void SolidForces<D>::copy_state_to_images(PointStore<D>& points) {
  for (const auto& [fictitious, source] : mirrors_) {
    coeff_a_[fictitious] = coeff_a_[source];
    coeff_b_[fictitious] = coeff_b_[source];
    points.dilatation[fictitious] = points.dilatation[source];
  }
  if (any_correspondence_) correspondence_.copy_mirrors(mirrors_, mirror_signs_);
}

template <int D>
void SolidForces<D>::force_pass(PointStore<D>& points, const BondFamilies& bonds) {
  const long n = static_cast<long>(points.size());
  const auto* y = points.position.data();
  const double* V = points.volume.data();
  // f_i = sum_j (t_ij + t_ji) Y/|Y| V_j over intact bonds.
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (laws_[points.material[i]].model == SolidModel::correspondence) continue;
    Vec<D> f = Vec<D>::Zero();
    const std::int64_t begin = bonds.offset[i], end = bonds.offset[i + 1];
    if (begin != end) {
      const MaterialLaw& law = laws_[points.material[i]];
      const bool pmb = law.model == SolidModel::pmb;
      const bool softening = law.softens();
      const double a_i = coeff_a_[i], b_i = coeff_b_[i];
      for (std::int64_t k = begin; k < end; ++k) {
        if (!bonds.intact[k]) continue;
        const Index j = bonds.partner[k];
        const Vec<D> Y = y[j] - y[i];
        const double r = Y.norm();
        const double r0 = bonds.length[k];
        const double e = r - r0;
        const double w = softening ? softened_weight(law, bonds, k) : bonds.weight[k];
        const double t = pmb ? pmb::bond_force(w, r0, e, b_i)
                             : lps::bond_force(w, r0, e, a_i, coeff_a_[j], b_i, coeff_b_[j]);
        f += (t * V[j] / r) * Y;
      }
    }
    points.internal_force[i] = f;
  }
  if (any_correspondence_) correspondence_.force_pass(points, bonds);
}

template <int D>
std::vector<double> SolidForces<D>::point_stiffness(const PointStore<D>& points,
                                                    const BondFamilies& bonds) const {
  // PMB c omega / |xi|; LPS omega (B/m_i + B/m_j + |A| D / m_i); correspondence: the LPS
  // bound of the same elastic constants plus the stabilisation, 2 G_s c omega / |xi|
  // (docs/models.md, "Correspondence").
  const long n = static_cast<long>(points.size());
  std::vector<double> out(points.size(), 0.0);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const std::int64_t begin = bonds.offset[i], end = bonds.offset[i + 1];
    if (begin == end) continue;
    const MaterialLaw& law = laws_[points.material[i]];
    double stiffness = 0;
    for (std::int64_t k = begin; k < end; ++k) {
      const Index j = bonds.partner[k];
      const double r0 = bonds.length[k];
      double c = 0;
      if (law.model == SolidModel::pmb) {
        c = pmb::bond_stiffness(law, bonds.weight[k], r0);
      } else {
        c = lps::bond_stiffness(law, laws_[points.material[j]], bonds.weight[k],
                                points.weighted_volume[i], points.weighted_volume[j]);
        if (law.model == SolidModel::correspondence)
          c += CorrespondenceForces<D>::stabilization_stiffness(law, bonds.weight[k], r0);
      }
      stiffness += c * points.volume[j];
    }
    out[i] = stiffness;
  }
  return out;
}

template <int D>
void SolidForces<D>::energy_density(const PointStore<D>& points, const BondFamilies& bonds,
                                    std::vector<double>& out) const {
  const long n = static_cast<long>(points.size());
  out.assign(n, 0.0);
  const auto* y = points.position.data();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const std::int64_t begin = bonds.offset[i], end = bonds.offset[i + 1];
    if (begin == end) continue;
    const MaterialLaw& law = laws_[points.material[i]];
    if (law.model == SolidModel::correspondence) continue;  // below
    const double m = points.weighted_volume[i];
    const double theta = points.dilatation[i];
    const bool softening = law.softens();
    double sum = 0;
    for (std::int64_t k = begin; k < end; ++k) {
      if (!bonds.intact[k]) continue;
      const Index j = bonds.partner[k];
      const double r0 = bonds.length[k];
      const double e = (y[j] - y[i]).norm() - r0;
      // A softened bond stores the energy of its secant stiffness.
      const double w = softening ? softened_weight(law, bonds, k) : bonds.weight[k];
      if (law.model == SolidModel::pmb)
        sum += pmb::bond_energy(law, w, r0, e) * points.volume[j];
      else
        sum += lps::bond_energy_term(law, w, r0, e, theta) * points.volume[j];
    }
    out[i] = law.model == SolidModel::pmb ? sum : lps::energy_density(law, sum, theta, m);
  }
  if (correspondence_.active()) correspondence_.energy_density(points, bonds, out);
}

template <int D>
void SolidForces<D>::record_in_situ_stretch(const PointStore<D>& points, BondFamilies& bonds) const {
  const long n = static_cast<long>(points.size());
  const auto* y = points.position.data();
  bonds.in_situ_stretch.assign(bonds.bonds(), 0.0f);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i)
    for (std::int64_t k = bonds.offset[i]; k < bonds.offset[i + 1]; ++k) {
      const double r0 = bonds.length[k];
      // Only the tension: a bond compressed in situ must still be stretched to s_c to break,
      // so that a bond never breaks, and drops its force, while it is in compression (a
      // compressive force released at once kicks its neighbours past s_c: the block shatters).
      const double stretch = ((y[bonds.partner[k]] - y[i]).norm() - r0) / r0;
      bonds.in_situ_stretch[k] = static_cast<float>(std::max(stretch, 0.0));
    }
}

template <int D>
void SolidForces<D>::update_damage(PointStore<D>& points, const BondFamilies& bonds) {
  const long n = static_cast<long>(points.size());
  if (damage_dirty_.size() != static_cast<std::size_t>(n)) damage_dirty_.assign(n, 1);
#pragma omp parallel for schedule(dynamic, 1024)
  for (long i = 0; i < n; ++i) {
    if (!damage_dirty_[i]) continue;
    damage_dirty_[i] = 0;
    const std::int64_t begin = bonds.offset[i], end = bonds.offset[i + 1];
    if (begin == end) {
      points.damage[i] = 0;
      continue;
    }
    const Influence& omega = laws_[points.material[i]].influence;
    double all = 0, intact = 0;
    for (std::int64_t k = begin; k < end; ++k) {
      const Index j = bonds.partner[k];
      // weight = omega * beta; damage weighs bonds by beta V' only (Eq. 12).
      const double share = bonds.weight[k] / omega(bonds.length[k]) * points.volume[j];
      all += share;
      if (bonds.intact[k]) intact += share;
    }
    points.damage[i] = all > 0 ? 1.0 - intact / all : 0.0;
  }
}

template class SolidForces<2>;
template class SolidForces<3>;

}  // namespace perifrac
