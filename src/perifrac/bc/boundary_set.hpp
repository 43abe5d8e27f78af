#pragma once
// Boundary conditions resolved to point lists: held components, prescribed
// velocities, ramped body-force layers and no-fail zones.
#include <string>
#include <vector>

#include "perifrac/spec/case_spec.hpp"
#include "perifrac/model/point_store.hpp"

namespace perifrac {

template <int D>
struct ResolvedBoundary {
  std::string name;
  std::vector<Index> points;
  bool constrained[3] = {false, false, false};  // fixed or prescribed velocity
  double velocity[3] = {0, 0, 0};               // prescribed velocity (0 when fixed)
  Vec<D> body_force = Vec<D>::Zero();
  std::vector<Vec<D>> point_force;  // a body force per point (cylinder_stress); else empty
  long ramp_steps = 0;
  bool has_body_force() const { return body_force.squaredNorm() > 0 || !point_force.empty(); }
  bool has_constraint() const { return constrained[0] || constrained[1] || constrained[2]; }
  double ramp(long step) const {
    if (ramp_steps <= 0) return 1.0;
    return step >= ramp_steps ? 1.0 : static_cast<double>(step) / static_cast<double>(ramp_steps);
  }
};

template <int D>
class BoundarySet {
 public:
  // Selects the points of each boundary spec (by region and optional body) and
  // sets the point flags. Throws InputError if a boundary selects no point.
  void resolve(const CaseSpec& spec, const std::vector<std::string>& body_names,
               PointStore<D>& points);

  // Sets held components' velocities (0 when fixed, else the prescribed value).
  // Applied before the drift, so positions follow: fixed components never move.
  void enforce_velocity(PointStore<D>& points) const;
  // Adds ramped body forces into points.force.
  void add_body_forces(PointStore<D>& points, long step) const;

  const std::vector<ResolvedBoundary<D>>& boundaries() const { return boundaries_; }
  // Reaction force of a constrained boundary: what the support applies to the body.
  Vec<D> reaction(const ResolvedBoundary<D>& boundary, const PointStore<D>& points) const;

 private:
  std::vector<ResolvedBoundary<D>> boundaries_;
};

}  // namespace perifrac
