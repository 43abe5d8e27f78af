#pragma once
// Geometric regions used to build bodies and to select points for boundary
// conditions. Regions are evaluated in 3D; 2D cases use z = 0 and 2D shapes
// (a box with two components, a circle/annulus, a polygon).
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "perifrac/core/types.hpp"

namespace perifrac {

struct Region;
using RegionPtr = std::shared_ptr<const Region>;

struct BoxShape {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
};
// In 3D: a cylinder along `axis` (unit vector) through `center`, between
// axial coordinates `axial_min` and `axial_max` measured from center.
// In 2D: a disc of the given radius around `center` (axis ignored).
// inner_radius > 0 makes it an annulus (2D) or a tube (3D).
struct CylinderShape {
  Vec3 center = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  double radius = 0;
  double inner_radius = 0;
  double axial_min = 0;
  double axial_max = 0;
};
struct PolygonShape {  // 2D only, vertices in order, implicitly closed
  std::vector<Vec3> vertices;
};
struct UnionShape {
  std::vector<RegionPtr> parts;
};
struct DifferenceShape {  // base minus every part of `minus`
  RegionPtr base;
  std::vector<RegionPtr> minus;
};
struct EverywhereShape {};

struct Region {
  std::variant<BoxShape, CylinderShape, PolygonShape, UnionShape, DifferenceShape,
               EverywhereShape>
      shape;
  // Tolerance-aware membership: points on the boundary (within `tolerance`) count as inside.
  bool contains(const Vec3& point, int dimension, double tolerance = 1e-12) const;
  // Axis-aligned bounding box; false if unbounded (EverywhereShape).
  bool bounds(Vec3& lower, Vec3& upper, int dimension) const;
};

}  // namespace perifrac
