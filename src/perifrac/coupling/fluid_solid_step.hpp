#pragma once
// The semi-Lagrangian fluid (docs/fluid.md) coupled to the solid points (paper §3,
// NOTES §3, docs/coupling.md). Owned by Simulation; the solid's own formulation is
// untouched: the coupling only adds a reaction force density to the solid points.
//
// Per step (called by Simulation::step):
//   advance(solid, dt)  kick v += dt f/rho, L(v^{n+1}) -> continuity, drift, (shift)
//   compute(solid, step) at the new configuration: families, wall families (every
//                        solid point within delta, a Verlet list
//                        filtered anew), wall pressure, Shepard
//                        filter every N steps, M (Eq. 32), L, stress, forces (Eq. 23,
//                        30-34) and the reaction on the solid points.
#include <string>
#include <vector>

#include "perifrac/spec/case_spec.hpp"
#include "perifrac/coupling/fluid_inflow.hpp"
#include "perifrac/fluid/fluid_fields.hpp"
#include "perifrac/fluid/fluid_influence.hpp"
#include "perifrac/fluid/fluid_store.hpp"
#include "perifrac/io/field_registry.hpp"
#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/csr_transpose.hpp"
#include "perifrac/neighbors/fluid_neighbors.hpp"
#include "perifrac/neighbors/wall_neighbors.hpp"

namespace perifrac {

struct FluidReport {
  double mass = 0;
  double kinetic = 0;
  double potential = 0;  // sum m (-g).(y - y0), relative to the initial state
  long penetrations = 0;
};

template <int D>
class FluidSolidStep {
 public:
  // Fills the fluid regions on the solids' lattice. `id_offset`: first global id.
  FluidSolidStep(const CaseSpec& spec, std::int64_t id_offset);

  bool empty() const { return points_.size() == 0; }
  const FluidPoints<D>& points() const { return points_; }
  const FluidMaterial& material() const { return material_; }
  double spacing() const { return dx_; }
  // sum omega V over a full lattice family, the point itself included (probe support).
  double full_support() const { return ref_.gamma0 + ref_.cell_volume; }
  // The fluid's stable time step (acoustic CFL, viscous, gravity terms).
  double time_step() const;

  // The symmetry planes' images (image index, real root): with coupling.mirror_walls the
  // images that no fluid point overlaps are walls too (the wall list decides which),
  // intact as their roots.
  void set_mirror_roots(const std::vector<std::pair<Index, Index>>& roots);

  // Forces at the current configuration. Solid points [0, solid_count) take part (and,
  // with coupling.mirror_walls, the uncovered images beyond; they receive no reaction).
  void compute(const PointStore<D>& solid, std::size_t solid_count, long step);
  // solid.force += the fluid's reaction force density (from the last compute()).
  void add_reaction(PointStore<D>& solid) const;
  // Kick, continuity with the updated velocity, drift (symplectic Euler).
  void advance(const PointStore<D>& solid, double dt);
  // Throws NumericalError on NaN, a move > dx in one step, or rho/rho0 outside [0.5, 2].
  void check(long step, double time, double dt) const;

  FluidReport report(const PointStore<D>& solid) const;
  // Inflow series columns and their values (fluid_inflow.hpp); empty without inflows.
  std::vector<std::string> inflow_columns() const;
  void inflow_values(std::vector<double>& row) const;
  const FluidInflow<D>& inflow() const { return inflow_; }
  FieldRegistry output_fields() const;
  std::size_t bytes() const { return points_.bytes() + fields_.bytes() + list_.bytes() + walls_.bytes(); }

 private:
  void build_wall_families(const PointStore<D>& solid, std::size_t solid_count);
  // The wall weight's share 1 - damage of solid point w (an image: that of its root).
  double wall_intact(const PointStore<D>& solid, Index w) const;
  void wall_pressures(const PointStore<D>& solid);
  void shepard_with_walls(const PointStore<D>& solid);
  void add_wall_shape(const PointStore<D>& solid);
  void add_wall_velocity_gradient(const PointStore<D>& solid, bool density_gradient = false);
  void wall_forces(const PointStore<D>& solid);
  void follow_solid(const PointStore<D>& solid, std::size_t solid_count);
  // End of advance(): prescribed points, released points, new slabs (fluid_inflow.cpp).
  void apply_inflow(double dt);
  // End of compute(): zero force on prescribed points, so that the kick leaves them at the
  // inflow velocity and the continuity of the next advance() sees the piston's velocity.
  void prescribe_inflow_forces();

  CaseSpec spec_;
  FluidMaterial material_;
  FluidReference ref_;
  FluidInfluence influence_;
  double dx_ = 0;
  Vec<D> gravity_ = Vec<D>::Zero();
  bool adami_ = true;
  bool free_slip_ = false;
  FluidPoints<D> points_;
  FluidFields<D> fields_;
  FluidVerletList<D> list_;
  std::vector<int> fluid_of_point_;  // index into spec.fluids
  std::vector<Vec<D>> initial_position_;
  // Wall (fluid -> solid) families of the current configuration, CSR.
  WallVerletList<D> walls_;
  const std::vector<std::int64_t>& wall_offset() const { return walls_.family().offset; }
  const std::vector<Index>& wall_partner() const { return walls_.family().partner; }
  std::vector<double> wall_weight_;  // omega (1 - damage) V_w: the weight in M, L and forces
  std::vector<Vec<D>> wall_pair_force_;  // force on the fluid point from this wall pair [N]
  // The wall families per solid point [0, solid_count): bond k and fluid point i, ascending i.
  CsrTranspose wall_t_;
  // Per solid point (indexed like the solid store), valid where touched.
  std::vector<double> wall_p_, wall_rho_, wall_den_;
  std::vector<Vec<D>> wall_vbar_;
  std::vector<Vec<D>> reaction_;  // force density on solid points [N/m^3]
  std::size_t solid_count_ = 0;
  std::vector<Index> root_of_;  // per solid index: the root of an image, else -1
  FluidInflow<D> inflow_;
  // Held points (kFluidHeld) follow the solid: omega-weighted solid neighbours within 2 delta
  // of their initial position (reference configuration), CSR, built on the first compute().
  bool has_held_ = false;
  bool follow_built_ = false;
  std::vector<std::int64_t> follow_offset_;
  std::vector<Index> follow_partner_;
  std::vector<double> follow_weight_;
};

}  // namespace perifrac
