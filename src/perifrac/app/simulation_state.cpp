// What a checkpoint holds of a Simulation (simulation.hpp: visit_state, restored). The
// case rebuilds everything else identically: the lattice and its cell sort, the bonds'
// partners and weights, the boundary sets, the mirror layers, the materials, the stable
// step. Everything listed here is read back bit for bit, so a restarted run continues with
// the very numbers the uninterrupted one had (tests/unit/test_restart.cpp).
#include "perifrac/app/simulation.hpp"

#include "perifrac/app/step_count.hpp"

namespace perifrac {

template <int D>
void Simulation<D>::visit_state(StateVisitor<D>& visitor) {
  auto entry = [&visitor](const std::string& name, auto& value) { visit_entry<D>(visitor, name, value); };
  entry("clock/step", step_);
  entry("clock/time", time_);
  entry("clock/dt", dt_);
  entry("solid/broken_halves", broken_halves_);
  entry("solid/external_work", external_work_);
  entry("solid/last_power", last_power_);  // the trapezoidal rule's left end
  entry("solid/initial_energy", initial_energy_);  // the energy guard's E0
  entry("solid/owned", points_.owned);
  // Every per-point array, the mirror images included (rows in memory order, each with its
  // global_id; the images' ids are negative).
  points_.for_each_field(visit_under(visitor, "solid/points/"));
  // The bonds' partners follow from the case; app/checkpoint.cpp writes them by global id
  // beside the flags, to check that they do.
  entry("solid/bonds/intact", bonds_.intact);
  // The softening bonds' peak stretch (fracture_law: bilinear; absent otherwise).
  if (!bonds_.peak_stretch.empty()) entry("solid/bonds/peak_stretch", bonds_.peak_stretch);
  // The in-situ stretches (in_situ: fracture_reference: in_situ; empty before the phase ends).
  if (spec_.in_situ.measures_from_in_situ()) entry("solid/bonds/in_situ_stretch", bonds_.in_situ_stretch);
  if (fluid_) {
    fluid_->for_each_state(visit_under(visitor, "fluid/"));
    walls_->for_each_state(visit_under(visitor, "walls/"));
    // The held-fluid follower builds its lists from the reference configuration on its
    // first call, the same after a restart: nothing to keep.
  }
  // The crack flow's fluid mass by bond (its cells follow from the broken bonds).
  if (crack_flow_) crack_flow_->for_each_state(visit_under(visitor, "crack_flow/"));
  if (contact_) contact_->for_each_state(visit_under(visitor, "contact/"));
  if (relaxation_) relaxation_->for_each_state(visit_under(visitor, "relaxation/"));
}

template <int D>
void Simulation<D>::restored() {
  if (fluid_) fluid_->restored();
  if (wall_view_) wall_view_->refresh(points_);  // the outputs before the next step read it
  if (contact_) contact_->restored(points_, bonds_);
  // The state pass without breaking recomputes, at the restored positions, the per-point
  // state that only outputs read between steps (the force-state coefficients, the
  // correspondence tensors): the energies of the first row after a restart see them.
  solid_.state_pass(points_, bonds_, false);
  sync_->solid_state(points_, solid_);
  // (Not the crack flow's evaluate: with a persistent crack fluid mass it would advance it.)
  // The end may have moved (a restart with another time.end_time, time.steps or
  // max_iterations); the step is the stored one.
  if (relaxation_)
    total_steps_ = spec_.time.max_iterations;
  else if (spec_.time.steps)
    total_steps_ = *spec_.time.steps;
  else
    total_steps_ = steps_to_end_time(spec_, dt_, stable_dt_);
}

template void Simulation<2>::visit_state(StateVisitor<2>&);
template void Simulation<3>::visit_state(StateVisitor<3>&);
template void Simulation<2>::restored();
template void Simulation<3>::restored();

}  // namespace perifrac
