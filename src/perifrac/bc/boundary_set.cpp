#include "perifrac/bc/boundary_set.hpp"

#include "perifrac/bc/face_layer.hpp"
#include "perifrac/core/error.hpp"

#include <numbers>

namespace perifrac {

namespace {

// A face pressure p on a segment of length L is the traction p over the area L t of the
// face (t the thickness): a force p L t along the normal, shared by the layer of points
// next to the face in proportion to their volume. The body force density is then
// p L t / sum V (= p / dx on a face along the lattice axes, docs/models.md), and the total
// is exactly p L t whatever the lattice.
template <int D>
void resolve_pressure(const CaseSpec& spec, const BoundarySpec& bc, int body_filter,
                      const PointStore<D>& points, ResolvedBoundary<D>& resolved) {
  const FaceSegment face{bc.face_a, bc.face_b, bc.face_normal};
  resolved.points = face_layer<D>(points, points.size(), face, spec.body_spacings(), body_filter);
  if (resolved.points.empty())
    throw InputError(spec.file, bc.source.line, bc.source.column, bc.source.key + ".pressure",
                     "the pressure face '" + bc.name + "' has no point within one spacing on "
                     "the side of its normal");
  double volume = 0;
  for (Index i : resolved.points) volume += points.volume[i];
  const double area = (bc.face_b - bc.face_a).norm() * (D == 2 ? spec.thickness : 1.0);
  resolved.body_force = from3<D>(bc.face_normal.normalized()) * (*bc.pressure * area / volume);
  resolved.ramp_steps = bc.ramp_steps;
}

// The traction t = (sigma_xx n_x, sigma_yy n_y, 0) on the lateral surface (area 2 pi R L) of
// a vertical cylinder, n radial: each of the region's points gets t(n_i) 2 pi R L / sum V, so
// the layers carry the surface's traction in proportion to volume (as a face pressure does)
// and the total is the surface integral of sigma . n (zero: a balanced confinement).
template <int D>
void resolve_cylinder_stress(const CaseSpec& spec, const BoundarySpec& bc, const PointStore<D>& points,
                             ResolvedBoundary<D>& resolved) {
  if constexpr (D == 3) {
    double volume = 0;
    for (Index i : resolved.points) volume += points.volume[i];
    const double scale = 2 * std::numbers::pi * bc.cylinder_radius * bc.cylinder_length / volume;
    for (Index i : resolved.points) {
      Vec<3> n = points.reference[i] - bc.cylinder_center;
      n[2] = 0;
      if (!(n.norm() > 0))
        throw InputError(spec.file, bc.source.line, bc.source.column, bc.source.key + ".cylinder_stress",
                         "a point of the region lies on the cylinder's axis (no radial direction)");
      n.normalize();
      resolved.point_force.push_back(
          Vec<3>((*bc.cylinder_stress)[0] * n[0], (*bc.cylinder_stress)[1] * n[1], 0) * scale);
    }
  }
}

}  // namespace

template <int D>
void BoundarySet<D>::resolve(const CaseSpec& spec, const std::vector<std::string>& body_names,
                             PointStore<D>& points) {
  boundaries_.clear();
  const double tolerance = 1e-9 * spec.min_body_spacing();
  for (const BoundarySpec& bc : spec.boundaries) {
    ResolvedBoundary<D> resolved;
    resolved.name = bc.name;
    int body_filter = -1;
    if (!bc.body.empty()) {
      for (std::size_t b = 0; b < body_names.size(); ++b)
        if (body_names[b] == bc.body) body_filter = static_cast<int>(b);
      if (body_filter < 0)
        throw InputError(spec.file, bc.source.line, bc.source.column, bc.source.key + ".body",
                         "unknown body '" + bc.body + "'");
    }
    if (bc.pressure) {
      resolve_pressure(spec, bc, body_filter, points, resolved);
      boundaries_.push_back(std::move(resolved));
      continue;
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (body_filter >= 0 && points.body[i] != body_filter) continue;
      if (bc.region->contains(to3<D>(points.reference[i]), D, tolerance))
        resolved.points.push_back(static_cast<Index>(i));
    }
    if (resolved.points.empty())
      throw InputError(spec.file, bc.source.line, bc.source.column, bc.source.key + ".region",
                       "boundary condition '" + bc.name + "' selects no point");
    for (int d = 0; d < D; ++d) {
      if (bc.fixed[d]) resolved.constrained[d] = true;
      if (bc.velocity[d]) {
        resolved.constrained[d] = true;
        resolved.velocity[d] = *bc.velocity[d];
      }
      resolved.body_force[d] = bc.body_force[d];
    }
    resolved.ramp_steps = bc.ramp_steps;
    if (bc.cylinder_stress) resolve_cylinder_stress(spec, bc, points, resolved);
    for (Index i : resolved.points) {
      for (int d = 0; d < D; ++d)
        if (resolved.constrained[d]) points.flags[i] |= fixed_flag(d);
      if (bc.no_fail) points.flags[i] |= kNoFail;
    }
    boundaries_.push_back(std::move(resolved));
  }
}

template <int D>
void BoundarySet<D>::enforce_velocity(PointStore<D>& points) const {
  for (const auto& bc : boundaries_) {
    if (!bc.has_constraint()) continue;
    for (Index i : bc.points)
      for (int d = 0; d < D; ++d)
        if (bc.constrained[d]) points.velocity[i][d] = bc.velocity[d];
  }
}

template <int D>
void BoundarySet<D>::add_body_forces(PointStore<D>& points, long step) const {
  for (const auto& bc : boundaries_) {
    if (!bc.has_body_force()) continue;
    const double ramp = bc.ramp(step);
    const Vec<D> b = bc.body_force * ramp;
    for (Index i : bc.points) points.force[i] += b;
    for (std::size_t k = 0; k < bc.point_force.size(); ++k) points.force[bc.points[k]] += bc.point_force[k] * ramp;
  }
}

template <int D>
std::array<ExactSum, D> BoundarySet<D>::reaction(const ResolvedBoundary<D>& boundary,
                                                 const PointStore<D>& points) const {
  std::array<ExactSum, D> total;
  for (Index i : boundary.points)
    for (int d = 0; d < D; ++d) total[d].add(-points.internal_force[i][d] * points.volume[i]);
  return total;
}

template <int D>
void BoundarySet<D>::keep_owned(const std::vector<Index>& local_of_whole, std::size_t owned) {
  for (ResolvedBoundary<D>& bc : boundaries_) {
    std::vector<Index> points;
    std::vector<Vec<D>> point_force;
    for (std::size_t k = 0; k < bc.points.size(); ++k) {
      const Index local = local_of_whole[bc.points[k]];
      if (local < 0 || static_cast<std::size_t>(local) >= owned) continue;
      points.push_back(local);
      if (!bc.point_force.empty()) point_force.push_back(bc.point_force[k]);
    }
    bc.points = std::move(points);
    bc.point_force = std::move(point_force);
  }
}

template class BoundarySet<2>;
template class BoundarySet<3>;

}  // namespace perifrac
