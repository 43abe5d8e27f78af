#pragma once
// Kinematics of the semi-Lagrangian fluid: shape tensor (Eq. 18), velocity
// gradient (Eq. 17) and continuity (Eq. 22). Each kernel is a loop over points
// (OpenMP) in which point i sums over its family and writes only its own entries.
//
// `family` is the current family (FluidVerletList::update), `omega` the influence
// per bond aligned with family.partner (compute_bond_weights), both for the
// positions in `points`. The accumulate_/finalize_ halves let the coupling add the
// contributions of fictitious (solid) neighbours to the raw sums before inversion.
#include <vector>

#include "perifrac/fluid/fluid_fields.hpp"
#include "perifrac/fluid/fluid_influence.hpp"
#include "perifrac/fluid/fluid_store.hpp"
#include "perifrac/neighbors/fluid_neighbors.hpp"

namespace perifrac {

// M^-1 of a symmetric M whose eigenvalues are first raised to at least `floor`
// (> 0). `floored` tells whether any was. Exact inverse (cofactors) when none is.
template <int D>
Mat<D> floored_inverse(const Mat<D>& M, double floor, bool& floored);

// fields.shape = sum omega Y (x) Y V',  fields.support = sum omega V',
// fields.support_grad = sum omega Y V'.
template <int D>
void accumulate_shape_tensors(const FluidPoints<D>& points, const FluidFamily& family,
                              const std::vector<double>& omega, FluidFields<D>& fields);

// fields.shape_inv from fields.shape, flooring eigenvalues at
// material.shape_floor * ref.m0; sets kFluidShapeFloored, and kFluidSurface where
// support < material.surface_ratio * ref.gamma0.
template <int D>
void finalize_shape_tensors(FluidPoints<D>& points, const FluidMaterial& material,
                            const FluidReference& ref, FluidFields<D>& fields);

template <int D>
void compute_shape_tensors(FluidPoints<D>& points, const FluidFamily& family,
                           const std::vector<double>& omega, const FluidMaterial& material,
                           const FluidReference& ref, FluidFields<D>& fields) {
  accumulate_shape_tensors(points, family, omega, fields);
  finalize_shape_tensors(points, material, ref, fields);
}

// fields.grad_v = sum omega (v' - v) (x) Y V' (raw, before M^-1); with
// `density_gradient`, fields.grad_rho = sum omega (rho' - rho) Y V' (raw).
template <int D>
void accumulate_velocity_gradient(const FluidPoints<D>& points, const FluidFamily& family,
                                  const std::vector<double>& omega, FluidFields<D>& fields,
                                  bool density_gradient = false);

// L = raw M^-1, grad rho = M^-1 raw, and fields.density_rate = -rho tr L.
template <int D>
void finalize_velocity_gradient(const FluidPoints<D>& points, FluidFields<D>& fields,
                                bool density_gradient = false);

// Needs fields.shape_inv of the same configuration (compute_shape_tensors).
template <int D>
void compute_velocity_gradient(const FluidPoints<D>& points, const FluidFamily& family,
                               const std::vector<double>& omega, FluidFields<D>& fields,
                               bool density_gradient = false) {
  accumulate_velocity_gradient(points, family, omega, fields, density_gradient);
  finalize_velocity_gradient(points, fields, density_gradient);
}

}  // namespace perifrac
