#pragma once
// One time step of the fluid stored in a crack (issue 16, part 2; docs/coupling.md,
// "Crack flow in time"): the cells' masses are the state, carried from step to step while
// the openings change with the solid. The Tait equation is linearised at p = 0,
// rho(p) = rho_0 (1 + p / K) (rho_0 the Tait's rho(0), K = rho0 c0^2; exact to (p/K)^2,
// 2e-5 at 10 MPa for water). A cell a holds mass m_a in the volume
//   V_a(p) = V_a* + sum_b C_ab p_b
// where V_a* is its volume at the next step as the solid would move without the cells'
// pressures, and C = dt^2 B^T M^-1 B the volume the faces gain in one explicit step from
// the pressures themselves (B: each cell's p A n on its two face points; M: their masses).
// The pressure is thus implicit in the solid's next step, which keeps a stiff fluid in a thin
// crack stable at the solid's time step (an explicit fluid spring K A / w between two face
// points would need dt < sqrt(2 w rho_s dx / K), ~1e-7 s for water at w = 0.1 mm):
//   filled   (m_a >= rho_0 V_a(p)): rho_0 (1 + p_a / K_a) V_a(p) = m_a, to first order in p/K
//   unfilled (m_a <  rho_0 (1 + p_c/K_a) V_a(p)): p_a = p_c, the rest of the gap is a cavity
//            (the fluid lag behind a crack tip); p_c the cavitation pressure, 0 by default
//            (no vapour pressure, no tension)
// Backward Euler: m_a' = m_a + dt [sum_links rho_ab T_ab (p_b' - p_a') + Q_a], the cubic
// law T_ab = w_ab^3 b_ab / (12 mu L_ab). The filled cells' pressures are solved with the
// unfilled ones held at 0 (link densities from the last iterate, Picard sweeps); a cell that
// fills or drains past 0 changes side and the step is solved again (an active set). The new
// masses are then summed from the fluxes of the final pressures, so the step conserves mass
// to round-off: the links' fluxes cancel in pairs, sum m' = sum m + dt sum Q + what the
// fixed cells delivered.
// With mu = 0 the flow has no resistance: every connected crack (cells joined by conducting
// links) takes one pressure, fixed by its stored mass and its volume.
#include <Eigen/SparseCore>
#include <cstdint>
#include <utility>
#include <vector>

#include "perifrac/fluid/crack_flow.hpp"

namespace perifrac {

struct CrackStorage {
  std::vector<double> volume;        // V_a* [m^3], > 0 (the caller floors it)
  std::vector<double> bulk_modulus;  // K_a [Pa]
  Eigen::SparseMatrix<double> compliance;  // C [m^3/Pa], symmetric positive semidefinite; may be empty (0 x 0)
  // The pressure of a cavity (an unfilled cell) [Pa, <= 0]: 0, a vapour cavity at no
  // pressure, or below it for a fluid that holds that much tension before it cavitates
  // (the M-vertex's fluid holds any: p -> -infinity at its tip).
  double cavitation_pressure = 0;
};

struct CrackFluidStepResult {
  std::vector<double> pressure;       // p_a' [Pa] (0 in unfilled cells)
  std::vector<std::uint8_t> filled;   // 1: the cell is full of fluid
  double mass_from_fixed = 0;         // what the fixed cells delivered this step [kg]
  std::vector<double> delivered;      // per cell: what it delivered as a fixed cell [kg] (0 if not
                                      // fixed; inviscid: a crack's delivery shared by its fixed cells)
  int active_set_rounds = 0;
};

// Advances `mass` (one entry per cell of `net`, kg) by dt with the sources Q [kg/s] per cell
// (empty: none). `fixed` holds cells at a pressure (reservoirs); their mass is set to what
// they hold at it. A link conducts only when its `opening` is > 0 (the caller decides which
// links are open). Requires mu >= 0.
CrackFluidStepResult advance_crack_fluid(const FluidMaterial& material, const CrackFlowNetwork& net,
                                         const CrackStorage& storage, double dt, std::vector<double>& mass,
                                         const std::vector<double>& source,
                                         const std::vector<std::pair<Index, double>>& fixed = {});

// The pressure of a cell holding `mass` in volume V (no compliance) with bulk modulus K:
// K (m / (rho_0 V) - 1), but not below the cavitation pressure p_c.
double crack_cell_pressure(const FluidMaterial& material, double mass, double volume, double bulk_modulus,
                           double cavitation_pressure = 0);

}  // namespace perifrac
