#pragma once
// State of the semi-Lagrangian fluid (paper §2.3), as a structure of arrays, and
// the constants of a fluid material. The per-step derived fields (M⁻¹, L, σM⁻¹,
// rates) live in FluidFields (fluid_fields.hpp), not here.
#include <cstdint>
#include <vector>

#include "perifrac/core/types.hpp"

namespace perifrac {

// Bit flags per fluid point. kFluidSurface and kFluidShapeFloored are outputs of
// compute_shape_tensors() and are rewritten every time it runs; the others are inputs.
enum FluidFlag : std::uint8_t {
  kFluidSurface = 1u << 0,        // support ratio gamma/gamma0 below FluidMaterial::surface_ratio
  kFluidShapeFloored = 1u << 1,   // an eigenvalue of M was raised to the floor
  kFluidPrescribed = 1u << 2,     // velocity prescribed (e.g. injection): no shifting
  kFluidNoShift = 1u << 3,        // excluded from particle shifting
  kFluidHeld = 1u << 4,           // held: position, zero velocity and density fixed (hold_pressure)
};

template <int D>
struct FluidPoints {
  std::vector<std::int64_t> global_id;  // survives reordering
  std::vector<std::uint8_t> flags;
  std::vector<Vec<D>> position;  // current position y
  std::vector<Vec<D>> velocity;
  std::vector<double> mass;      // constant [kg]; 2D volumes (and masses) are per thickness
  std::vector<double> density;   // rho [kg/m^3]
  std::vector<double> volume;    // V = mass / density; keep in sync with update_volumes()
  std::vector<double> pressure;  // p(rho) of the last compute_pressure()

  std::size_t size() const { return position.size(); }

  // Every per-point array, listed once: f(name, array) (resize, reorder, memory count,
  // and checkpoints, packing and migration).
  template <typename F>
  void for_each_field(F&& f) {
    f("global_id", global_id);
    f("flags", flags);
    f("position", position);
    f("velocity", velocity);
    f("mass", mass);
    f("density", density);
    f("volume", volume);
    f("pressure", pressure);
  }
  template <typename F>
  void for_each_field(F&& f) const {
    const_cast<FluidPoints&>(*this).for_each_field(
        [&f](const char* name, const auto& values) { f(name, values); });
  }

  // New entries are zero.
  void resize(std::size_t n);
  // V = m / rho for every point.
  void update_volumes();
  // Reorders every array by `order` (new index k holds old point order[k]).
  // A FluidVerletList built before must be invalidated afterwards.
  void permute(const std::vector<Index>& order);
  std::size_t bytes() const;
};

// Where negative pressures are clipped to zero (NOTES §2: a Shepard sum or a
// stretched surface gives p < 0 and spurious attraction at a free surface).
enum class PressureClamp : std::uint8_t { none, surface, all };

struct FluidMaterial {
  // Equation of state (Eq. 35, Tait, rho0 in the prefactor).
  double rho0 = 1000.0;       // reference density [kg/m^3]
  double c0 = 1500.0;         // numerical sound speed [m/s]
  double n = 7.0;             // Tait exponent
  double p_b = 0.0;           // background pressure [Pa]
  PressureClamp clamp = PressureClamp::none;
  // Physical viscosity.
  double mu = 0.0;            // dynamic viscosity [Pa s]
  // Artificial viscosity (Eqs. 25-28): linear and quadratic coefficients.
  double C_l = 0.0;
  double C_q = 0.0;
  // Particle shifting (Eq. 29).
  double C_PST = 0.0;         // 0 switches shifting off
  double v_max = 0.0;         // expected maximum velocity [m/s]
  double shift_cap = 0.1;     // |delta x| <= shift_cap * dx
  // Fluid-solid repulsion (Eq. 33), used by the coupling.
  double C_RF = 0.01;
  // Density re-initialisation (Eq. 24) every this many steps; 0 = never.
  int reinit_interval = 0;
  // Surface points (kFluidSurface) keep rho >= rho(p = 0) after each continuity step.
  bool surface_density_floor = false;
  // Density diffusion (delta-SPH form with the gradient correction, docs/fluid.md):
  // D rho/Dt += delta_D c0 (delta/2) * (corrected non-local Laplacian of rho); 0 = off.
  double density_diffusion = 0.0;
  // Influence function (Eq. 4, Gaussian) and horizon delta = horizon_factor * dx.
  double alpha = 0.4;
  double horizon_factor = 3.0;
  // Shape tensor: smallest eigenvalue floored at shape_floor * (full-support eigenvalue).
  double shape_floor = 0.2;
  // Free surface: support ratio gamma / gamma0 below this.
  double surface_ratio = 0.95;
  // Acoustic CFL number of the time-step estimate: dt <= cfl dx / (c0 + v_max).
  double cfl = 0.2;

  // Nominal horizon (sets the Gaussian width).
  double horizon(double dx) const { return horizon_factor * dx; }
  // Search radius of the families: the horizon widened by 1e-9 (relative) so that
  // lattice points at exactly delta are included on both sides despite round-off.
  double search_radius(double dx) const { return horizon(dx) * (1.0 + 1e-9); }
  // B = rho0 c0^2 / n, the Tait stiffness.
  double tait_b() const { return rho0 * c0 * c0 / n; }
};

}  // namespace perifrac
