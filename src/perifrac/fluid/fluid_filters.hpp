#pragma once
// Corrections applied between steps: density re-initialisation (Shepard filter,
// Eq. 24) and particle shifting (Eq. 29, Xu et al. 2009) with the first-order
// Taylor correction of velocity and density.
#include <vector>

#include "perifrac/fluid/fluid_fields.hpp"
#include "perifrac/fluid/fluid_influence.hpp"
#include "perifrac/fluid/fluid_store.hpp"
#include "perifrac/neighbors/fluid_neighbors.hpp"

namespace perifrac {

// rho_i = (m_i + sum omega m_j) / (V_i + sum omega V_j)  (omega(0) = 1: the point
// itself included), then V = m / rho. With `skip_surface`, points flagged
// kFluidSurface keep their density (a truncated sum underestimates it there).
template <int D>
void shepard_filter(FluidPoints<D>& points, const FluidFamily& family,
                    const std::vector<double>& omega, bool skip_surface = false);

// fields.shift = delta x_i = -C_PST v_shift dt sum_j (rbar_i / |Y_ij|)^2 N_ij
// (N_ij = Y_ij/|Y_ij| from i to j, rbar_i the mean neighbour distance), for
// kFluidSurface points only its part tangent to the surface (normal along
// -fields.support_grad), capped at |delta x| <= shift_cap * dx. Zero for points
// flagged kFluidPrescribed or kFluidNoShift and for points without neighbours.
// v_shift is the velocity scale (material.v_max, or e.g. the current top speed).
template <int D>
void compute_shift(const FluidPoints<D>& points, const FluidFamily& family,
                   const FluidMaterial& material, double dx, double dt, double v_shift,
                   FluidFields<D>& fields);

// Moves the points by fields.shift and corrects to first order:
//   y += dx,  v += L dx,  rho += grad(rho) . dx,  V = m / rho.
// Needs fields.grad_v and fields.grad_rho of the configuration before the move
// (compute_velocity_gradient(..., density_gradient = true)).
template <int D>
void apply_shift(FluidPoints<D>& points, const FluidFields<D>& fields);

}  // namespace perifrac
