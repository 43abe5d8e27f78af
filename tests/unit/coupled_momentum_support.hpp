#pragma once
// Shared by the fluid-solid momentum tests (test_fluid_coupling.cpp,
// test_multi_resolution.cpp): run a coupled case to its end and balance the momenta.
#include "perifrac/app/simulation.hpp"

namespace perifrac {

struct MomentumBalance {
  Vec<2> fluid = Vec<2>::Zero();    // sum m v over the fluid points
  Vec<2> solid = Vec<2>::Zero();    // sum rho V v over the real solid points
  Vec<2> balance = Vec<2>::Zero();  // fluid + solid, corrected for the half kicks (below)
};

// Initialises `sim`, runs all its steps and returns the momenta. The solid (leapfrog) has
// had dt sum F^k - dt/2 F^0 + dt/2 F^n of the pair forces, the fluid (symplectic Euler)
// dt sum F^k: the balance subtracts dt/2 (F^n - F^0) of the solid's total force.
inline MomentumBalance run_and_balance_momentum(Simulation<2>& sim) {
  auto solid_force = [&sim] {
    Vec<2> f = Vec<2>::Zero();
    for (std::size_t i = 0; i < sim.real_points(); ++i) f += sim.points().volume[i] * sim.points().force[i];
    return f;
  };
  sim.initialise();
  const Vec<2> f0 = solid_force();
  for (long s = 0; s < sim.total_steps(); ++s) sim.step();
  MomentumBalance m;
  const auto& f = sim.fluid()->points();
  for (std::size_t i = 0; i < f.size(); ++i) m.fluid += f.mass[i] * f.velocity[i];
  const auto& p = sim.points();
  for (std::size_t i = 0; i < sim.real_points(); ++i) m.solid += p.density[i] * p.volume[i] * p.velocity[i];
  m.balance = m.fluid + m.solid - 0.5 * sim.dt() * (solid_force() - f0);
  return m;
}

}  // namespace perifrac
