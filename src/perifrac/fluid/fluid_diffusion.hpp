#pragma once
// Density diffusion in the continuity equation: the delta-SPH term of Molteni &
// Colagrossi (2009) with the gradient correction of Antuono et al. (2010), written
// with the peridynamic weights (docs/fluid.md). A weakly compressible fluid at the
// paper's c0 = 1500 m/s turns tiny density noise into large pressure noise
// (dp = c0^2 drho); this term damps that noise without touching the velocity field.
//
//   D rho_i/Dt += delta_D c0 h (2 / m0) sum_j omega [(rho_j - rho_i) - (g_i + g_j).Y / 2] V_j
//
// h = delta / 2 (the SPH smoothing length of a kernel of support delta), m0 the
// full-support eigenvalue of M (so that (2/m0) sum omega (f_j - f_i) V_j is the
// Laplacian of f at an interior point), g = grad rho (fields.grad_rho, M^-1 applied).
// The bracket vanishes for linear and quadratic density fields, so hydrostatic
// stratification is left alone even where the family is truncated (walls, free
// surface); the pair term is antisymmetric, so sum V_i D rho_i/Dt is unchanged.
#include <vector>

#include "perifrac/fluid/fluid_fields.hpp"
#include "perifrac/fluid/fluid_influence.hpp"
#include "perifrac/fluid/fluid_store.hpp"
#include "perifrac/neighbors/fluid_neighbors.hpp"

namespace perifrac {

// fields.density_rate += the term above (no-op when material.density_diffusion == 0).
// Needs fields.grad_rho of this configuration.
template <int D>
void add_density_diffusion(const FluidPoints<D>& points, const FluidFamily& family,
                           const std::vector<double>& omega, const FluidMaterial& material,
                           const FluidReference& ref, double dx, FluidFields<D>& fields);

}  // namespace perifrac
