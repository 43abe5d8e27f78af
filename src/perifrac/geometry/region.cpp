#include "perifrac/geometry/region.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace perifrac {

namespace {

template <class>
inline constexpr bool always_false = false;

bool box_contains(const BoxShape& box, const Vec3& p, int dimension, double tol) {
  for (int i = 0; i < dimension; ++i)
    if (p[i] < box.min[i] - tol || p[i] > box.max[i] + tol) return false;
  return true;
}

bool cylinder_contains(const CylinderShape& c, const Vec3& p, int dimension, double tol) {
  double radial = 0;
  if (dimension == 2) {
    radial = std::hypot(p.x() - c.center.x(), p.y() - c.center.y());
  } else {
    const Vec3 d = p - c.center;
    const double axial = d.dot(c.axis);  // axis is a unit vector (see region.hpp)
    if (axial < c.axial_min - tol || axial > c.axial_max + tol) return false;
    radial = (d - axial * c.axis).norm();
  }
  if (radial > c.radius + tol) return false;
  // The hole: only points strictly inside inner_radius (beyond tol) are excluded,
  // so the inner surface itself belongs to the region like every other boundary.
  return c.inner_radius <= 0 || radial >= c.inner_radius - tol;
}

double distance_to_segment_2d(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double ex = b.x() - a.x(), ey = b.y() - a.y();
  const double px = p.x() - a.x(), py = p.y() - a.y();
  const double len2 = ex * ex + ey * ey;
  const double t = len2 > 0 ? std::clamp((px * ex + py * ey) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(px - t * ex, py - t * ey);
}

bool polygon_contains(const PolygonShape& poly, const Vec3& p, double tol) {
  const auto& v = poly.vertices;
  const std::size_t n = v.size();
  if (n < 3) return false;
  // Boundary first: ray casting is unreliable for points on an edge.
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    if (distance_to_segment_2d(p, v[j], v[i]) <= tol) return true;
  // Even-odd rule with a ray towards +x; the half-open test (yi > y) != (yj > y)
  // counts a vertex on the ray exactly once.
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const double yi = v[i].y(), yj = v[j].y();
    if ((yi > p.y()) != (yj > p.y())) {
      const double x_cross = v[j].x() + (p.y() - yj) * (v[i].x() - v[j].x()) / (yi - yj);
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

}  // namespace

bool Region::contains(const Vec3& point, int dimension, double tolerance) const {
  return std::visit(
      [&](const auto& s) -> bool {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxShape>) {
          return box_contains(s, point, dimension, tolerance);
        } else if constexpr (std::is_same_v<S, CylinderShape>) {
          return cylinder_contains(s, point, dimension, tolerance);
        } else if constexpr (std::is_same_v<S, PolygonShape>) {
          return polygon_contains(s, point, tolerance);
        } else if constexpr (std::is_same_v<S, UnionShape>) {
          return std::any_of(s.parts.begin(), s.parts.end(), [&](const RegionPtr& r) {
            return r && r->contains(point, dimension, tolerance);
          });
        } else if constexpr (std::is_same_v<S, DifferenceShape>) {
          // The same tolerance makes a point on a removed part's boundary count
          // as inside that part, and so as removed.
          if (!s.base || !s.base->contains(point, dimension, tolerance)) return false;
          return std::none_of(s.minus.begin(), s.minus.end(), [&](const RegionPtr& r) {
            return r && r->contains(point, dimension, tolerance);
          });
        } else if constexpr (std::is_same_v<S, EverywhereShape>) {
          return true;
        } else {
          static_assert(always_false<S>, "unhandled region shape");
        }
      },
      shape);
}

bool Region::bounds(Vec3& lower, Vec3& upper, int dimension) const {
  const bool bounded = std::visit(
      [&](const auto& s) -> bool {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxShape>) {
          lower = s.min;
          upper = s.max;
          return true;
        } else if constexpr (std::is_same_v<S, CylinderShape>) {
          if (dimension == 2) {
            lower = s.center - Vec3(s.radius, s.radius, 0);
            upper = s.center + Vec3(s.radius, s.radius, 0);
            return true;
          }
          // The end discs' centres, widened per axis by the disc's extent along
          // it: radius * sqrt(1 - axis_i^2) for a unit axis.
          const Vec3 end_a = s.center + s.axial_min * s.axis;
          const Vec3 end_b = s.center + s.axial_max * s.axis;
          for (int i = 0; i < 3; ++i) {
            const double extent = s.radius * std::sqrt(std::max(0.0, 1.0 - s.axis[i] * s.axis[i]));
            lower[i] = std::min(end_a[i], end_b[i]) - extent;
            upper[i] = std::max(end_a[i], end_b[i]) + extent;
          }
          return true;
        } else if constexpr (std::is_same_v<S, PolygonShape>) {
          if (s.vertices.empty()) return false;
          lower = upper = s.vertices.front();
          for (const Vec3& v : s.vertices) {
            lower = lower.cwiseMin(v);
            upper = upper.cwiseMax(v);
          }
          return true;
        } else if constexpr (std::is_same_v<S, UnionShape>) {
          if (s.parts.empty()) return false;  // nothing to bound (the reader forbids it)
          bool first = true;
          for (const RegionPtr& part : s.parts) {
            Vec3 lo, hi;
            if (!part || !part->bounds(lo, hi, dimension)) return false;
            lower = first ? lo : Vec3(lower.cwiseMin(lo));
            upper = first ? hi : Vec3(upper.cwiseMax(hi));
            first = false;
          }
          return true;
        } else if constexpr (std::is_same_v<S, DifferenceShape>) {
          // Removing parts never grows a region: the base's box is a valid bound.
          return s.base && s.base->bounds(lower, upper, dimension);
        } else if constexpr (std::is_same_v<S, EverywhereShape>) {
          return false;
        } else {
          static_assert(always_false<S>, "unhandled region shape");
        }
      },
      shape);
  if (bounded && dimension == 2) lower.z() = upper.z() = 0;
  return bounded;
}

}  // namespace perifrac
