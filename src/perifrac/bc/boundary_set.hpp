#pragma once
// Boundary conditions resolved to point lists: held components, prescribed
// velocities, ramped body-force layers and no-fail zones.
#include <array>
#include <string>
#include <vector>

#include "perifrac/core/exact_sum.hpp"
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

  // A distributed run keeps a rank's share of the points (sync/rank_share.hpp): each list
  // becomes its points that this rank owns, as local indices (local_of_whole[i] in
  // [0, owned); -1 or a ghost's index drops the point, whose owner applies the condition).
  void keep_owned(const std::vector<Index>& local_of_whole, std::size_t owned);

  const std::vector<ResolvedBoundary<D>>& boundaries() const { return boundaries_; }
  // Reaction force of a constrained boundary, what the support applies to the body, over
  // this rank's points: exact sums per component (a distributed run adds the ranks' sums,
  // and the total is the same for any number of ranks).
  std::array<ExactSum, D> reaction(const ResolvedBoundary<D>& boundary, const PointStore<D>& points) const;

 private:
  std::vector<ResolvedBoundary<D>> boundaries_;
};

}  // namespace perifrac
