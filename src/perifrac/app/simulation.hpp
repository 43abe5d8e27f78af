#pragma once
// Simulation owns all state of one case: points, bonds, materials, boundary
// conditions, the fluid, the couplings and the clock. It knows nothing of files;
// app/run_case drives it and writes the output. Its step plans (step(), relax_step(),
// the order of every phase of every medium and the sync points between them) are in
// app/step_plan.cpp.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "perifrac/spec/case_spec.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/app/state_visitor.hpp"
#include "perifrac/bc/boundary_set.hpp"
#include "perifrac/bc/mirror_layers.hpp"
#include "perifrac/contact/contact_forces.hpp"
#include "perifrac/coupling/crack_flow_coupling.hpp"
#include "perifrac/coupling/held_fluid.hpp"
#include "perifrac/coupling/wall_coupling.hpp"
#include "perifrac/fluid/fluid_system.hpp"
#include "perifrac/sync/whole_solid_view.hpp"
#include "perifrac/integrate/dynamic_relaxation.hpp"
#include "perifrac/model/field_registry.hpp"
#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/bond_family.hpp"
#include "perifrac/solid/body_lattice.hpp"
#include "perifrac/solid/material_law.hpp"
#include "perifrac/solid/solid_forces.hpp"
#include "perifrac/sync/ghost_sync.hpp"

namespace perifrac {

struct BodySummary {
  std::string name;
  long points = 0;
  long bonds = 0;  // bond pairs (each counted once)
  double spacing = 0;
  double horizon = 0;
};

struct EnergyReport {
  double kinetic = 0;
  double strain = 0;
  double external_work = 0;  // work done on the system by supports, body forces, gravity, damping
  double contact = 0;        // potential of the contact forces (internal to the system)
  double total() const { return kinetic + strain + contact - external_work; }
};

template <int D>
class Simulation {
 public:
  // memory_limit: the bytes the case may need at most (--max-memory; 0: no limit but the
  // machine's available memory); a case estimated above it is refused (memory_estimate.hpp).
  explicit Simulation(const CaseSpec& spec, std::size_t memory_limit = 0);

  // Evaluates forces at the initial configuration; called once before step().
  void initialise();
  // One velocity-Verlet step. Throws NumericalError if the state goes unstable.
  void step();
  // time.solver static: one adaptive-dynamic-relaxation iteration (unit fictitious step;
  // step_index() counts iterations, time() stays 0). Throws NumericalError if unstable.
  void relax_step();
  // The static residual of the current iterate (integrate/dynamic_relaxation.hpp).
  Residual residual() const { return static_residual(points_); }
  bool is_static() const { return relaxation_ != nullptr; }
  double relaxation_damping() const { return relaxation_ ? relaxation_->damping() : 0.0; }
  // Recomputes bond forces (and breaks bonds if allowed) at the current positions.
  // crack_flow_dt: the time the crack's fluid advances by (dynamic solver; 0: its pressures
  // at the stored masses).
  void compute_forces(bool allow_breaking = true, double crack_flow_dt = 0);

  const CaseSpec& spec() const { return spec_; }
  // All points; those from real_points() on (the store's ghosts) are mirror images.
  PointStore<D>& points() { return points_; }
  std::size_t real_points() const { return points_.owned; }
  const PointStore<D>& points() const { return points_; }
  BondFamilies& bonds() { return bonds_; }
  const BondFamilies& bonds() const { return bonds_; }
  // The bond shares cut by the precracks, as broken bonds (solid/bond_builder.hpp).
  const BondFamilies& precrack_cut() const { return precrack_cut_; }
  const std::vector<MaterialLaw>& laws() const { return laws_; }
  // Each body's lattice and law (its `laws` member is empty: the laws are laws()).
  const LatticePlan& lattice_plan() const { return lattice_plan_; }
  const std::vector<BodySummary>& body_summaries() const { return body_summaries_; }
  const BoundarySet<D>& boundaries() const { return boundaries_; }
  // Set-up warnings (app/unheld_bodies.hpp): one line each, without the "perifrac: warning:"
  // prefix; `check` and `run` print them.
  const std::vector<std::string>& setup_warnings() const { return setup_warnings_; }

  long step_index() const { return step_; }
  double time() const { return time_; }
  double dt() const { return dt_; }
  double stable_dt() const { return stable_dt_; }
  long total_steps() const { return total_steps_; }
  long broken_bond_halves() const { return broken_halves_; }  // every rank's
  // Every rank's points and bond pairs (the bodies' counts; real_points() is this rank's).
  long total_points() const;
  long bond_pairs() const;
  // Distributed runs (sync/rank_share.hpp): this process holds its share of the points;
  // serial_index(i) is point i's index in the whole (one-rank) store, the order every
  // tie is broken in so that ranks choose as one rank would.
  bool distributed() const { return !serial_index_.empty(); }
  long serial_index(std::size_t i) const {
    return serial_index_.empty() ? static_cast<long>(i) : static_cast<long>(serial_index_[i]);
  }
  // The points of the whole (one-rank) store: the real ones and the mirror images.
  long whole_points() const { return distributed() ? whole_points_ : static_cast<long>(points_.size()); }
  // Ghost points this rank sends per exchange (0 on one rank).
  std::size_t halo_points_sent() const { return halo_points_sent_; }
  // Reaction of a constrained boundary over every rank's points (collective).
  Vec<D> reaction(const ResolvedBoundary<D>& boundary) const;
  std::size_t memory_bytes() const {
    return points_.bytes() + bonds_.bytes() + (fluid_ ? fluid_->bytes() + walls_->bytes() : 0) +
           (contact_ ? contact_->bytes() : 0) + (wall_view_ ? wall_view_->store().bytes() : 0);
  }
  // The coupled fluid (null when the case has no fluids).
  const FluidSystem<D>* fluid() const { return fluid_.get(); }
  // The fluid's walls (null when the case has no fluid points).
  const WallCoupling<D>* wall_coupling() const { return walls_.get(); }
  // The crack flow (null unless coupling.crack_flow: lubrication).
  const CrackFlowCoupling<D>* crack_flow() const { return crack_flow_.get(); }
  // The fluid's totals and the points that leaked into a solid (fluid cases only).
  FluidReport fluid_report() const;
  // Contact forces between solid points (null when the case has no `contact`).
  const ContactForces<D>* contact() const { return contact_.get(); }

  // Checkpoints (app/checkpoint.cpp; both in app/simulation_state.cpp): visit_state hands
  // every entry of the state that a step reads and the case does not determine to a
  // writer or a reader, by name; after a reader, restored() rebuilds what derives from it.
  void visit_state(StateVisitor<D>& visitor);
  void restored();

  EnergyReport energies() const;
  std::vector<double> strain_energy_density() const;
  double max_damage() const;
  FieldRegistry output_fields() const;

 private:
  void build_points();
  void build_fluid();
  // A distributed run: partitions the whole store and keeps this rank's share, its bonds,
  // boundary lists and halo, and with a fluid of points the whole solid's view its walls
  // read (simulation_distribute.cpp).
  void distribute();
  // The collective end of a check: when any rank found `problem`, every rank throws the
  // NumericalError of the rank whose problem comes first in the whole store's order
  // (`serial`: the failing point's serial index), so no rank waits for an exchange that
  // never comes, and all report the message one rank would.
  void agree_on_failure(const NumericalError* problem, long serial) const;
  double estimate_stable_dt() const;
  // S_i = sum_j C_ij V_j: the stiffness bound behind the stable step and the ADR density.
  std::vector<double> point_stiffness() const;
  // Phases of the step plans (step_plan.cpp).
  void half_kick_solid();
  void drift_solid(double step_length);
  void fluid_advance();
  void fluid_forces();
  void apply_loads();
  double external_power() const;
  void check_state() const;
  // K <= E0 + W (the energy balance, dissipation >= 0): a kinetic energy far beyond the
  // initial energy plus the work done on the solid means the explicit scheme went unstable
  // before any point moved a spacing in a step (a dt above the stable one: 100 x the kinetic
  // energy and spurious fracture, once reported "completed"). Throws NumericalError.
  void check_energy_growth() const;
  static constexpr long kEnergyCheckEvery = 1;  // O(points): as cheap as check_state
  static constexpr double kEnergyGrowthLimit = 10;

  CaseSpec spec_;
  std::vector<MaterialLaw> laws_;
  LatticePlan lattice_plan_;
  std::vector<double> density_of_material_;
  PointStore<D> points_;
  BondFamilies bonds_;
  BondFamilies precrack_cut_;  // the bond shares the precracks took (crack faces)
  BoundarySet<D> boundaries_;
  MirrorLayers<D> mirrors_;
  std::unique_ptr<GhostSync<D>> sync_;  // the sync points' implementation (mirror images)
  SolidForces<D> solid_;
  std::unique_ptr<FluidSystem<D>> fluid_;          // case `fluids` only
  std::unique_ptr<WallCoupling<D>> walls_;         // with fluid_
  std::unique_ptr<HeldFluidFollower<D>> held_;     // with fluid_
  // A distributed run with fluid points: the whole solid, which the (undivided) fluid's
  // walls read; null otherwise, and the walls read points_.
  std::unique_ptr<WholeSolidView<D>> wall_view_;
  const PointStore<D>& wall_solid() const { return wall_view_ ? wall_view_->store() : points_; }
  std::vector<RegionPtr> rigid_regions_;           // penetration count of the fluid
  std::unique_ptr<CrackFlowCoupling<D>> crack_flow_;  // coupling.crack_flow: lubrication
  // crack_feed: points: a crack cell within this distance of fluid points is a mouth [m]
  // (1.5 x the coarser of the solid's and the fluid's spacing: the first cell of a crack at a
  // wall, not the next one in); 0: the crack flow is fed at its inlet.
  double crack_mouth_radius_ = 0;
  std::unique_ptr<ContactForces<D>> contact_;  // case `contact` only
  std::unique_ptr<DynamicRelaxation<D>> relaxation_;  // time.solver static only
  std::vector<BodySummary> body_summaries_;
  std::vector<std::string> body_names_;
  std::vector<std::string> setup_warnings_;
  long step_ = 0;
  double time_ = 0;
  double dt_ = 0;
  double stable_dt_ = 0;
  long total_steps_ = 0;
  long broken_halves_ = 0;
  std::vector<Index> serial_index_;   // distributed runs: local point -> whole store
  std::size_t halo_points_sent_ = 0;
  long whole_points_ = 0;
  double max_damage_ = 0;             // distributed runs: every rank's, after each evaluation
  double external_work_ = 0;
  double last_power_ = 0;
  double initial_energy_ = 0;  // K + U + C at t = 0 (initialise)
};

}  // namespace perifrac
