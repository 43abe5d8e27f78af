#pragma once
// The bond loops of the total-Lagrangian solid. The laws live one model a file:
// lps_model.hpp, pmb_model.hpp (their per-bond formulas, called from these loops) and
// correspondence_forces (its own passes, called from here). The constitutive constants come
// from MaterialLaw; the dispatch on the model happens once per point, never per bond.
//
// Two passes with a sync point between them (the step plan, app/step_plan.hpp): the state
// pass (bond breaking, dilatation, the force-state coefficients) and the force pass, which
// reads its partners' state, images and (under MPI) ghosts included.
#include <vector>

#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/bond_family.hpp"
#include "perifrac/solid/correspondence_forces.hpp"
#include "perifrac/solid/material_law.hpp"

namespace perifrac {

template <int D>
class SolidForces {
 public:
  SolidForces(const std::vector<MaterialLaw>& laws, int dimension)
      : laws_(laws), dimension_(dimension), correspondence_(laws) {}

  // Pass 1: breaks overstretched bonds (when allowed), computes the dilatation and the
  // force-state coefficients of every point with bonds. Returns the bond halves broken.
  long state_pass(PointStore<D>& points, BondFamilies& bonds, bool allow_breaking);
  // Sync point "solid state": each mirror image takes its root's state (set_mirrors).
  void copy_state_to_images(PointStore<D>& points);
  // Pass 2: points.internal_force from the intact bonds and the state of both ends.
  void force_pass(PointStore<D>& points, const BondFamilies& bonds);
  // The three in order, for callers without a step plan (tests, benchmarks).
  long compute(PointStore<D>& points, BondFamilies& bonds, bool allow_breaking) {
    const long broken = state_pass(points, bonds, allow_breaking);
    copy_state_to_images(points);
    force_pass(points, bonds);
    return broken;
  }

  // S_i = sum_j C_ij V_j, C_ij the bond's stiffness d(pair force density)/d(extension):
  // the bound behind the stable step and the ADR density (contact adds its own).
  std::vector<double> point_stiffness(const PointStore<D>& points, const BondFamilies& bonds) const;

  // Fictitious mirror points have no bonds; their per-point state (dilatation and
  // the force-state coefficients, invariant under reflection) is that of their
  // real source. Pairs (fictitious, real source); `signs` (same order, may be empty when no
  // material is correspondence) the diagonal of the reflection from the source to the image,
  // for the tensor state of correspondence points (R A R).
  void set_mirrors(std::vector<std::pair<Index, Index>> mirrors, std::vector<Vec<D>> signs = {}) {
    mirrors_ = std::move(mirrors);
    mirror_signs_ = std::move(signs);
    if (mirror_signs_.size() != mirrors_.size()) mirror_signs_.assign(mirrors_.size(), Vec<D>::Ones());
  }

  // The per-point arrays of pass 1 that the force pass reads at a partner besides the
  // store's dilatation: f(array) for each (the LPS/PMB force-state coefficients and, with a
  // correspondence material, its B tensors and stabilisation factors), so that a GhostSync
  // can bring them to the ghosts. f takes std::vector<double>& and std::vector<Mat<D>>&.
  template <typename F>
  void for_each_partner_state(F&& f) {
    f(coeff_a_);
    f(coeff_b_);
    correspondence_.for_each_partner_state(f);
  }

  // The correspondence state (F, P) of the last compute(); active() is false when no
  // material is correspondence.
  const CorrespondenceForces<D>& correspondence() const { return correspondence_; }
  // (The laws may be filled after construction, so this looks at them each time.)
  bool has_correspondence() const {
    for (const MaterialLaw& law : laws_)
      if (law.model == SolidModel::correspondence) return true;
    return false;
  }

  bool has_softening() const {
    for (const MaterialLaw& law : laws_)
      if (law.softens()) return true;
    return false;
  }
  // Sizes bonds.peak_stretch (zeros) when a material softens and it does not fit the bonds;
  // empties it otherwise. The state pass calls it; the set-up too, before a restart reads it.
  void prepare_bonds(BondFamilies& bonds) const {
    if (!has_softening())
      bonds.peak_stretch.clear();
    else if (bonds.peak_stretch.size() != bonds.bonds())
      bonds.peak_stretch.assign(bonds.bonds(), 0.0f);
  }

  // Strain energy density of each point [J/m^3] at the current configuration
  // (uses the dilatation of the last compute()).
  void energy_density(const PointStore<D>& points, const BondFamilies& bonds,
                      std::vector<double>& out) const;

  // Stores every bond's current stretch, where it is tensile (else 0), in
  // bonds.in_situ_stretch: from now on the fracture criterion (and a softening bond's peak)
  // counts from it (in_situ: the end of the phase).
  void record_in_situ_stretch(const PointStore<D>& points, BondFamilies& bonds) const;

  // Damage (Eq. 12) of the points whose families changed since the last call.
  void update_damage(PointStore<D>& points, const BondFamilies& bonds);
  void mark_all_damage_dirty(std::size_t n) { damage_dirty_.assign(n, 1); }

 private:
  const std::vector<MaterialLaw>& laws_;
  int dimension_;
  // The force-state coefficients of pass 1, per point (images: their root's).
  std::vector<double> coeff_a_;  // LPS: A theta / m
  std::vector<double> coeff_b_;  // LPS: B / m;  PMB: c
  bool any_correspondence_ = false;
  std::vector<std::uint8_t> damage_dirty_;
  std::vector<std::pair<Index, Index>> mirrors_;
  std::vector<Vec<D>> mirror_signs_;
  CorrespondenceForces<D> correspondence_;
};

}  // namespace perifrac
