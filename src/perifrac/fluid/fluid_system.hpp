#pragma once
// The semi-Lagrangian fluid on its own (docs/fluid.md): its points, material, Verlet list,
// per-step fields and inflow, built from a FluidSetup (not from the whole case). It offers
// the fluid's phases one by one; the step plan (app/step_plan.cpp) calls them in order and
// puts the wall coupling's phases (coupling/wall_coupling.hpp) between them, so the fluid
// knows nothing of solids.
#include <algorithm>
#include <string>
#include <vector>

#include "perifrac/fluid/fluid_fields.hpp"
#include "perifrac/fluid/fluid_filters.hpp"
#include "perifrac/fluid/fluid_forces.hpp"
#include "perifrac/fluid/fluid_inflow.hpp"
#include "perifrac/fluid/fluid_influence.hpp"
#include "perifrac/fluid/fluid_setup.hpp"
#include "perifrac/fluid/fluid_store.hpp"
#include "perifrac/fluid/fluid_timestep.hpp"
#include "perifrac/model/field_registry.hpp"
#include "perifrac/neighbors/fluid_neighbors.hpp"
#include "perifrac/comm/row_share.hpp"

namespace perifrac {

struct FluidReport {
  double mass = 0;
  double kinetic = 0;
  double potential = 0;  // sum m (-g).(y - y0), relative to the initial state
  long penetrations = 0;
};

template <int D>
class FluidSystem {
 public:
  // Fills the fluid regions on the lattice. `id_offset`: the first global id.
  FluidSystem(const FluidSetup& setup, std::int64_t id_offset);

  bool empty() const { return points_.size() == 0; }
  FluidPoints<D>& points() { return points_; }
  const FluidPoints<D>& points() const { return points_; }
  FluidFields<D>& fields() { return fields_; }
  const FluidFields<D>& fields() const { return fields_; }
  const FluidMaterial& material() const { return material_; }
  const FluidInfluence& influence() const { return influence_; }
  const FluidReference& reference() const { return ref_; }
  const FluidFamily& family() const { return list_.family(); }
  const std::vector<double>& weights() const { return list_.weights(); }
  double spacing() const { return dx_; }
  const Vec<D>& gravity() const { return gravity_; }
  const std::vector<Vec<D>>& initial_positions() const { return initial_position_; }
  const std::string& fluid_name(Index i) const { return names_[fluid_of_point_[i]]; }
  // The points of fluid f (the setup's order).
  long points_of(int f) const {
    return static_cast<long>(std::count(fluid_of_point_.begin(), fluid_of_point_.end(), f));
  }
  // sum omega V over a full lattice family, the point itself included (probe support).
  double full_support() const { return ref_.gamma0 + ref_.cell_volume; }
  // The stable time step (acoustic CFL, viscous, gravity terms).
  double time_step() const { return fluid_time_step(material_, dx_, material_.v_max, gravity_.norm()); }
  // Whether continuity also needs grad rho (shifting or density diffusion).
  bool needs_density_gradient() const { return material_.C_PST > 0 || material_.density_diffusion > 0; }

  // A distributed run: every rank holds the whole fluid and sweeps its share of the families,
  // the sweeps' results all-gathered after each (comm/row_share.hpp).
  void divide_work(const Communicator& comm) {
    list_.share_rows(RowShare(comm));
    list_.invalidate();
  }

  // --- Phases of the force evaluation, in the order the step plan calls them ---
  void update_families() { list_.update(points_.position); }
  // Every point held (hold_pressure) and no inflow: the fluid is a reservoir that follows
  // the solid (coupling/held_fluid.hpp), whose pairs may be fixed (fix_pairs).
  bool all_held() const {
    if (points_.size() == 0 || !inflow_.empty()) return false;
    for (const std::uint8_t flags : points_.flags)
      if (!(flags & kFluidHeld)) return false;
    return true;
  }
  // The families keep the pairs of their first build (FluidVerletList::fix_pairs).
  void fix_pairs() { list_.fix_pairs(); }
  void pressure() { compute_pressure(points_, material_); }
  bool reinitialise_density_now(long step) const {
    return material_.reinit_interval > 0 && step > 0 && step % material_.reinit_interval == 0;
  }
  // Shepard filter (Eq. 24): rho = (m + sum w m') / (V + sum w V'), the fluid partners
  // first, then `add_walls(i, sum_m, sum_v)` adds the wall terms of point i.
  template <typename WallSums>
  void shepard_filter(WallSums&& add_walls);
  void shape_gradient_and_viscosity_rates();  // M, the raw L, the viscosity rates
  void finalize_shape();
  void finalize_velocity_gradient(bool density_gradient = false);
  void stress_and_viscosity_factors();
  void momentum_and_viscosity();
  // The forces of every rank's block gathered (a distributed run); zero force on prescribed
  // points: they keep the inflow velocity.
  void finish_forces();
  // This rank's block of the points (every point on one rank): the walls' terms sweep it.
  std::pair<long, long> rows() const { return list_.share().rows(static_cast<long>(points_.size())); }
  const RowShare& row_share() const { return list_.share(); }

  // --- Phases of the advance (symplectic Euler) ---
  void kick(double dt);
  void continuity_gradient(bool density_gradient);  // raw L (and grad rho) with velocities v^{n+1}
  void density_diffusion();
  void drift(double dt);              // rho += dt Drho/Dt, y += dt v (held points stay)
  void surface_density_floor();       // free-surface points keep rho >= rho(p = 0)
  void update_volumes() { points_.update_volumes(); }
  // Particle shifting, points for which `excluded(i)` is true left out for this call.
  template <typename Excluded>
  void shift(double dt, Excluded&& excluded);
  void apply_inflow(double dt);
  // In a drained in-situ phase: every point back to its initial density (and volume), the
  // inflows' points at rest where they are (fluid_inflow.hpp, hold).
  void drain(double dt);

  // Throws NumericalError on NaN, a move > dx in one step, or rho/rho0 outside [0.5, 2].
  void check(long step, double time, double dt) const;
  FluidReport report() const;  // without penetrations (the coupling counts those)
  std::vector<std::string> inflow_columns() const { return inflow_.columns(); }
  void inflow_values(std::vector<double>& row) const { inflow_.values(points_, fluid_of_point_, row); }
  const FluidInflow<D>& inflow() const { return inflow_; }
  FieldRegistry output_fields() const;
  std::size_t bytes() const { return points_.bytes() + fields_.bytes() + list_.bytes(); }

  // Checkpoints, f(name, value): the points (injected ones included), the fields of the
  // last evaluation, which fluid each point is, the families' last build and the inflow.
  // Then restored() rebuilds the families as they were.
  template <typename F>
  void for_each_state(F&& f) {
    auto under = [&f](std::string prefix) {
      return [&f, prefix](const std::string& name, auto& value) { f(prefix + name, value); };
    };
    points_.for_each_field(under("points/"));
    fields_.for_each_field(under("fields/"));
    f("fluid_of_point", fluid_of_point_);
    f("initial_position", initial_position_);
    f("initial_density", initial_density_);
    list_.for_each_state(under("families/"));
    inflow_.for_each_state(under("inflow/"));
  }
  void restored() { list_.restored(points_.position); }

 private:
  FluidMaterial material_;
  FluidReference ref_;
  FluidInfluence influence_;
  double dx_ = 0;
  Vec<D> gravity_ = Vec<D>::Zero();
  FluidPoints<D> points_;
  FluidFields<D> fields_;
  FluidVerletList<D> list_;
  std::vector<int> fluid_of_point_;  // index into the setup's fluids
  std::vector<std::string> names_;   // per fluid
  std::vector<Vec<D>> initial_position_;
  std::vector<double> initial_density_;  // of the points present at the start (drain)
  FluidInflow<D> inflow_;
};

template <int D>
template <typename WallSums>
void FluidSystem<D>::shepard_filter(WallSums&& add_walls) {
  const long n = static_cast<long>(points_.size());
  const FluidFamily& fam = list_.family();
  const std::vector<double>& omega = list_.weights();
  std::vector<double> filtered(points_.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (points_.flags[i] & (kFluidSurface | kFluidHeld)) {  // truncated sum / held density
      filtered[i] = points_.density[i];
      continue;
    }
    double sm = points_.mass[i], sv = points_.volume[i];
    for (std::int64_t k = fam.offset[i]; k < fam.offset[i + 1]; ++k) {
      const Index j = fam.partner[k];
      sm += omega[k] * points_.mass[j];
      sv += omega[k] * points_.volume[j];
    }
    add_walls(static_cast<Index>(i), sm, sv);
    filtered[i] = sm / sv;
  }
  list_.share().gather(filtered);  // the rows other ranks summed (their families are theirs)
  points_.density.swap(filtered);
  points_.update_volumes();
}

template <int D>
template <typename Excluded>
void FluidSystem<D>::shift(double dt, Excluded&& excluded) {
  if (!(material_.C_PST > 0)) return;
  const long n = static_cast<long>(points_.size());
  // The excluded points' flag is set for this call only; points the user excluded stay so.
  std::vector<Index> held;
  for (long i = 0; i < n; ++i)
    if (excluded(static_cast<Index>(i)) && !(points_.flags[i] & kFluidNoShift)) {
      points_.flags[i] |= kFluidNoShift;
      held.push_back(static_cast<Index>(i));
    }
  compute_shift(points_, list_.family(), material_, dx_, dt, material_.v_max, fields_);
  list_.share().gather(fields_.shift);
  apply_shift(points_, fields_);
  for (const Index i : held) points_.flags[i] &= static_cast<std::uint8_t>(~kFluidNoShift);
}

}  // namespace perifrac
