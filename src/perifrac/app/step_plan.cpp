// The step plans: every phase of every medium of one step, in order, with the sync points
// (GhostSync, sync/ghost_sync.hpp) where a later phase reads state an earlier one wrote at
// other points. One plan per solver: step() (velocity Verlet; the fluid by symplectic
// Euler inside it) and relax_step() (adaptive dynamic relaxation). Nothing else orders a
// step; a new term goes into the phase that owns its medium (docs/architecture.md).
#include <algorithm>
#include <cmath>

#include "perifrac/comm/communicator.hpp"

#include "perifrac/app/simulation.hpp"

namespace perifrac {

// ---------------------------------------------------------------- dynamic step
//  1. solid: half kick v += dt/2 f/rho; velocity conditions   -> sync velocities
//  2. fluid: advance (kick, continuity with walls, drift, shift, inflow)
//  3. solid: drift y += dt v                                  -> sync positions
//  4. force evaluation at the new configuration (compute_forces below)
//  5. loads: gravity, damping, body forces, the fluid's reaction
//  6. solid: half kick; velocity conditions                   -> sync velocities
//  7. external work (trapezoidal), stability checks
template <int D>
void Simulation<D>::step() {
  const double half = 0.5 * dt_;
  half_kick_solid();
  boundaries_.enforce_velocity(points_);
  sync_->velocities(points_);
  if (fluid_) fluid_advance();
  drift_solid(dt_);
  sync_->positions(points_);
  ++step_;
  time_ += dt_;
  compute_forces(true, dt_);
  apply_loads();
  half_kick_solid();
  boundaries_.enforce_velocity(points_);
  sync_->velocities(points_);
  const double power = external_power();
  external_work_ += half * (last_power_ + power);
  last_power_ = power;
  check_state();
  if (step_ % kEnergyCheckEvery == 0) check_energy_growth();
  if (fluid_) fluid_->check(step_, time_, dt_);
}

// ---------------------------------------------------------------- static iteration
//  1. ADR velocity update; held components stay             -> sync velocities
//  2. solid: drift by the unit fictitious step                -> sync positions
//  3. force evaluation (the same phases as a dynamic step; the held fluid follows the
//     solid and its walls count as at rest)
//  4. loads; stability check
template <int D>
void Simulation<D>::relax_step() {
  relaxation_->update_velocity(points_);
  boundaries_.enforce_velocity(points_);  // held components stay put (static: no velocities)
  sync_->velocities(points_);
  drift_solid(1.0);  // unit fictitious step
  sync_->positions(points_);
  ++step_;
  compute_forces(true);
  apply_loads();
  check_state();
}

// ---------------------------------------------------------------- force evaluation
//  solid state pass (breaking, dilatation)  -> sync solid state
//  solid force pass; damage                 -> sync damage
//  contact (internal force)
//  fluid and walls (fluid_forces below)
//  crack flow: cells of the broken bonds, their pressures (static: steady; dynamic: the
//  stored fluid advanced by crack_flow_dt)
template <int D>
void Simulation<D>::compute_forces(bool allow_breaking, double crack_flow_dt) {
  const Communicator& comm = Communicator::world();
  // The in-situ phase (in_situ.steps N): no bond breaks up to step N, and the state after
  // step N is the in-situ state, whose stretches become the criterion's reference, once (a
  // restart past it reads them back). Breaking and injection start with step N + 1.
  const InSituSpec& in_situ = spec_.in_situ;
  const bool in_situ_phase = in_situ.holds(step_);
  if (in_situ.measures_from_in_situ() && step_ >= in_situ.steps && bonds_.in_situ_stretch.empty())
    solid_.record_in_situ_stretch(points_, bonds_);
  const bool breaking = allow_breaking && !in_situ_phase;
  broken_halves_ += comm.sum(solid_.state_pass(points_, bonds_, breaking));
  sync_->solid_state(points_, solid_);
  solid_.force_pass(points_, bonds_);
  solid_.update_damage(points_, bonds_);
  sync_->damage(points_);
  if (distributed()) {  // every rank's largest damage, for the progress line and the output
    double largest = 0;
    for (std::size_t i = 0; i < points_.owned; ++i) largest = std::max(largest, points_.damage[i]);
    max_damage_ = comm.max(largest);
  }
  if (contact_) contact_->add_forces(points_, bonds_);  // internal: part of internal_force
  if (fluid_) fluid_forces();
  // The crack flow on the cells of this step's broken bonds (after the damage sync).
  if (crack_flow_) {
    crack_flow_->hold_inlet(in_situ_phase);  // the injection starts after the in-situ phase
    if (is_static())
      crack_flow_->evaluate(points_, bonds_, precrack_cut_, broken_halves_);
    else if (crack_mouth_radius_ > 0 && fluid_) {  // crack_feed: points
      const CrackMouths<D> mouths(fluid_->points(), fluid_->material(), crack_mouth_radius_);
      crack_flow_->advance(crack_flow_dt, points_, bonds_, precrack_cut_, broken_halves_, &mouths);
      mouths.take(fluid_->points(), crack_flow_->mouth_deliveries());
    } else {
      crack_flow_->advance(crack_flow_dt, points_, bonds_, precrack_cut_, broken_halves_);
    }
  }
}

template <int D>
void Simulation<D>::initialise() {
  compute_forces(true);
  apply_loads();
  boundaries_.enforce_velocity(points_);
  sync_->velocities(points_);
  last_power_ = external_power();
  const EnergyReport start = energies();
  initial_energy_ = start.kinetic + start.strain + start.contact;
}

// ---------------------------------------------------------------- phases

template <int D>
void Simulation<D>::half_kick_solid() {
  const long n = static_cast<long>(points_.size());
  const double half = 0.5 * dt_;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (points_.flags[i] & kRigid) continue;
    points_.velocity[i] += (half / points_.density[i]) * points_.force[i];
  }
}

template <int D>
void Simulation<D>::drift_solid(double step_length) {
  const long n = static_cast<long>(points_.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (points_.flags[i] & (kRigid | kFictitious)) continue;
    points_.position[i] += step_length * points_.velocity[i];
  }
}

// The fluid's symplectic Euler advance: kick with the force of the last evaluation, then
// the continuity with the new velocities on the families of y^n (NOTES §3), then the drift.
template <int D>
void Simulation<D>::fluid_advance() {
  FluidSystem<D>& fluid = *fluid_;
  if (fluid.empty()) return;
  fluid.kick(dt_);
  const bool gradient = fluid.needs_density_gradient();
  fluid.continuity_gradient(gradient);
  if (wall_view_) wall_view_->refresh_velocities(points_);  // the half kick's
  walls_->add_velocity_gradient(fluid, wall_solid(), gradient);
  fluid.finalize_velocity_gradient(gradient);
  fluid.density_diffusion();
  fluid.drift(dt_);
  fluid.surface_density_floor();
  fluid.update_volumes();
  // Wall points are not in the shift sum, so it would push a point next to a wall into the
  // wall (the dam break leaked through its bottom): points with a wall neighbour (families
  // of the last evaluation) are not shifted.
  fluid.shift(dt_, [this](Index i) { return walls_->has_wall(i); });
  // The advance belongs to step_ + 1 (counted after it).
  if (spec_.in_situ.drains_fluid(step_ + 1))
    fluid.drain(dt_);  // the borehole open to the pump while the rock is confined
  else
    fluid.apply_inflow(dt_);  // prescribed points and new slabs at the inlet
}

// The fluid's forces at the current configuration, the walls' terms between its phases.
template <int D>
void Simulation<D>::fluid_forces() {
  FluidSystem<D>& fluid = *fluid_;
  if (fluid.empty()) return;
  if (wall_view_) wall_view_->refresh(points_);  // after the drift and the damage update
  const PointStore<D>& solid = wall_solid();
  if (!held_->empty()) held_->follow(fluid, solid);
  fluid.update_families();
  walls_->build_families(fluid, solid);  // weights omega (1 - damage) V: after the damage sync
  fluid.pressure();
  sync_->fluid_state(fluid.points());
  // The wall acceleration is that of the last evaluation: points_.force is summed anew
  // by apply_loads, after this phase.
  walls_->wall_pressures(fluid, solid);
  if (fluid.reinitialise_density_now(step_)) {
    fluid.shepard_filter([this](Index i, double& m, double& v) { walls_->add_shepard_sums(i, m, v); });
    fluid.pressure();
    walls_->wall_pressures(fluid, solid);
  }
  // Two fused sweeps over the fluid families (fluid/fluid_fused_passes.hpp), the walls'
  // shares added before each finalisation.
  fluid.shape_gradient_and_viscosity_rates();
  walls_->add_shape(fluid, solid);
  fluid.finalize_shape();
  fluid.pressure();  // the surface clamp with this step's surface flags
  walls_->add_velocity_gradient(fluid, solid);
  fluid.finalize_velocity_gradient();
  fluid.stress_and_viscosity_factors();
  fluid.momentum_and_viscosity();
  walls_->forces(fluid, solid);
  fluid.finish_forces();  // inflow points are not kicked (fluid_inflow.cpp)
}

template <int D>
void Simulation<D>::apply_loads() {
  const long n = static_cast<long>(points_.size());
  const Vec<D> g = from3<D>(spec_.gravity);
  const bool in_situ_damping = spec_.in_situ.holds(step_) && spec_.in_situ.damping;
  const double c = in_situ_damping ? *spec_.in_situ.damping : spec_.damping;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const double rho = points_.density[i];
    points_.force[i] = points_.internal_force[i] + rho * g - (c * rho) * points_.velocity[i];
  }
  boundaries_.add_body_forces(points_, step_);
  if (fluid_ && !fluid_->empty()) {
    if (wall_view_)
      walls_->add_reaction(points_, serial_index_);  // the owned points' share of the whole
    else
      walls_->add_reaction(points_);
  }
  if (crack_flow_) crack_flow_->add_loads(points_, points_.force);  // the crack's fluid on its faces
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace perifrac
