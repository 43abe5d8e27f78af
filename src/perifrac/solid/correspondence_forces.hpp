#pragma once
// The non-ordinary correspondence solid (paper Eqs. 7-10) with the zero-energy-mode
// control of Silling (2017, CMAME 322). Per point: shape tensor K = sum w xi (x) xi V,
// deformation gradient F = (sum w Y (x) xi V) K^-1 over the intact bonds, first Piola
// stress P from the point's StressLaw; per bond the force state
//   T_ij = w (P_i K_i^-1 xi + g_i z_ij),  z_ij = Y - F_i xi,  g_i = G_s c'_i
// (docs/models.md, "Correspondence"). SolidForces calls the passes for the points of
// correspondence materials; the model is dispatched once per point.
#include <cstdint>
#include <utility>
#include <vector>

#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/bond_family.hpp"
#include "perifrac/solid/material_law.hpp"

namespace perifrac {

template <int D>
class CorrespondenceForces {
 public:
  explicit CorrespondenceForces(const std::vector<MaterialLaw>& laws) : laws_(laws) {}

  // Pass 1 for every point of a correspondence material: breaks overstretched bonds
  // (when allowed), builds K and F over the intact bonds and evaluates the stress law.
  // Sets dilatation = tr F - D and flags changed families in damage_dirty.
  // Returns the number of bond halves broken.
  long state_pass(PointStore<D>& points, BondFamilies& bonds, bool allow_breaking,
                  std::vector<std::uint8_t>& damage_dirty);

  // Fictitious points: the state of their real source reflected, A -> R A R with
  // R = diag(signs) (the product of the reflections that made the image).
  void copy_mirrors(const std::vector<std::pair<Index, Index>>& mirrors,
                    const std::vector<Vec<D>>& signs);

  // Pass 2: f_i = sum_j (T_ij - T_ji) V_j for the points of correspondence materials.
  void force_pass(PointStore<D>& points, const BondFamilies& bonds) const;

  // W = W_law(F) + (g/2) sum w |z|^2 V for the points of correspondence materials.
  void energy_density(const PointStore<D>& points, const BondFamilies& bonds,
                      std::vector<double>& out) const;

  // The zero-energy-mode control's bond stiffness 2 G_s c omega / |xi| (stable step).
  static double stabilization_stiffness(const MaterialLaw& law, double w, double r0) {
    return 2.0 * law.stabilization * law.pmb_c * w / r0;
  }
  bool active() const { return !F_.empty(); }
  // What the force pass reads at a partner j (B_j, g_j): f(array) for each, once prepared
  // (the first state pass of a case with a correspondence material, on every rank).
  template <typename F>
  void for_each_partner_state(F&& f) {
    if (!active()) return;
    f(B_);
    f(g_);
  }
  // Of the last state_pass; identity / zero for points of other models.
  const Mat<D>& deformation_gradient(Index i) const { return F_[i]; }
  // First Piola stress P of point i (zero where K is singular or for other models).
  Mat<D> stress(Index i, const PointStore<D>& points) const;
  // 3 x 3 row-major F and P for output; 2D plane strain: F_zz = 1, P_zz = sigma_zz.
  void output_tensors(Index i, const PointStore<D>& points, double* F, double* P) const;
  // Points whose shape tensor was singular (too few intact bonds) in the last pass:
  // they carry a zero force state.
  long singular_points() const { return singular_count_; }

 private:
  void prepare(const PointStore<D>& points, const BondFamilies& bonds);

  const std::vector<MaterialLaw>& laws_;
  std::vector<Mat<D>> F_;      // deformation gradient
  std::vector<Mat<D>> B_;      // P K^-1 - g F (so that T = w (B xi + g Y))
  std::vector<double> g_;      // G_s c'_i, 0 where K is singular
  std::vector<double> scale_;  // c'_i = pmb_c sum w V / r0 / sum w V over the reference family
  std::vector<std::uint8_t> singular_;
  long singular_count_ = 0;
};

}  // namespace perifrac
