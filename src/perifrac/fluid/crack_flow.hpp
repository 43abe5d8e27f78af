#pragma once
// Lubrication flow in a crack narrower than a spacing (issue 16, part 2; docs/coupling.md,
// "Crack flow"): the fluid in the crack as an aperture field on a network of cells (crack
// face elements) joined by links, not as particles. Per cell a, of face area A_a (2D: length
// x thickness) and opening w_a, the mass m_a = rho(p_a) w_a A_a obeys
//   dm_a/dt = sum_links rho_ab T_ab (p_b - p_a) + Q_a,   T_ab = w_ab^3 b_ab / (12 mu L_ab)
// (the cubic law, Poiseuille flow between parallel plates; b_ab the link's cross width,
// 2D: the thickness; L_ab the distance between the cell centres), with the fluid's own Tait
// equation of state and viscosity. The diffusivity w^2 / (12 mu c_f) of a water-filled crack
// is ~1e3 m^2/s at w = 0.1 mm, so an explicit step would be ~1e-10 s: each step is implicit
// (backward Euler in p, the density linearised about the last iterate, a few Picard sweeps),
// a sparse symmetric positive definite solve (Eigen's SimplicialLDLT).
#include <array>
#include <vector>

#include "perifrac/core/types.hpp"
#include "perifrac/fluid/fluid_store.hpp"

namespace perifrac {

struct CrackFlowNetwork {
  std::vector<double> area;     // A_a: face area of the cell [m^2] (2D: length x thickness)
  std::vector<double> opening;  // w_a [m]
  struct Link {
    std::array<Index, 2> cells;
    double length = 0;  // L_ab: centre to centre [m]
    double width = 0;   // b_ab: the cross width of the flow path [m] (2D: the thickness)
    double opening = 0; // w_ab [m]
  };
  std::vector<Link> links;
  std::size_t cells() const { return area.size(); }
};

class CrackFlow {
 public:
  // Every cell starts at pressure `p_initial`. Requires mu > 0.
  CrackFlow(const FluidMaterial& material, CrackFlowNetwork network, double p_initial);

  // Holds cell a at pressure p (a reservoir: the fluid points at the crack's mouth).
  void fix_pressure(Index a, double p);
  // One backward-Euler step of dt with mass sources Q [kg/s] per cell (empty: none).
  // The fixed cells' exchange with the rest is the reservoir's inflow (mass_from_fixed()).
  void step(double dt, const std::vector<double>& source = {});

  const std::vector<double>& pressure() const { return p_; }
  double density(Index a) const;
  // m_a of the free cells summed [kg] (the fixed cells are reservoirs).
  double stored_mass() const;
  // Mass that entered the free cells from the fixed ones since the start [kg].
  double mass_from_fixed() const { return from_fixed_; }
  // Mass flux along link k from cells[0] to cells[1] at the current pressures [kg/s].
  double link_mass_flux(std::size_t k) const;
  const CrackFlowNetwork& network() const { return net_; }

 private:
  double transmissibility(std::size_t k) const;
  double compressibility_mass(Index a, double p) const;  // w A drho/dp at p

  FluidMaterial material_;
  CrackFlowNetwork net_;
  std::vector<double> p_;
  std::vector<std::uint8_t> fixed_;
  double from_fixed_ = 0;
};

}  // namespace perifrac
