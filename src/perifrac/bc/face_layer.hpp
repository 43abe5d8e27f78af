#pragma once
// The layer of points next to a face segment (2D): what a face pressure loads and what
// an aperture output measures. Selected by reference position, so it is fixed for a run.
#include <vector>

#include "perifrac/model/point_store.hpp"

namespace perifrac {

struct FaceSegment {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  Vec3 normal = Vec3::Zero();  // any length; normalised here
};

// Indices (below `count`, non-rigid, of `body` unless it is negative) of the points whose
// reference position projects onto the segment (0 <= s <= |b - a|, within a round-off
// tolerance) and lies on the side of `normal` at a distance d with 0 < d <= depth, the
// depth of the point's body. With depth = the body's spacing this is one lattice layer on
// a face along the lattice axes.
template <int D>
std::vector<Index> face_layer(const PointStore<D>& points, std::size_t count,
                              const FaceSegment& face, const std::vector<double>& depth_by_body,
                              int body = -1);

// Position along the face (s, from a) and distance from it (d, along the normal) of x.
template <int D>
void face_coordinates(const FaceSegment& face, const Vec<D>& x, double& s, double& d);

}  // namespace perifrac
