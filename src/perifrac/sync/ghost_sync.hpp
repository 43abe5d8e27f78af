#pragma once
// The step plan's sync points (app/step_plan.cpp): after each phase that writes state a
// later phase reads at its partners, the ghosts (PointStore [owned, size())) are brought
// up to date through this one interface. Its first implementation, MirrorSync, makes the
// mirror images at symmetry planes; an MPI implementation exchanges with other ranks at
// the same points, so the plan does not change.
#include "perifrac/fluid/fluid_store.hpp"
#include "perifrac/model/point_store.hpp"
#include "perifrac/solid/solid_forces.hpp"

namespace perifrac {

template <int D>
class GhostSync {
 public:
  virtual ~GhostSync() = default;
  // Ghost positions after the drift (the bond and wall loops read partners' positions).
  virtual void positions(PointStore<D>& points) = 0;
  // Ghost velocities after each kick and velocity condition (the fluid's walls read them).
  virtual void velocities(PointStore<D>& points) = 0;
  // Between the solid's two passes: the per-point state the force pass reads at its
  // partners (dilatation, force-state coefficients, correspondence tensors).
  virtual void solid_state(PointStore<D>& points, SolidForces<D>& solid) = 0;
  // After the damage update (the walls' intact share reads it).
  virtual void damage(PointStore<D>& points) = 0;
  // After the fluid's pressure (the wall pressures and forces read partners' p and rho).
  virtual void fluid_state(FluidPoints<D>& fluid) = 0;
};

}  // namespace perifrac
