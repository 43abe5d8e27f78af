#pragma once
// Fills a region with lattice nodes: square (optionally rotated) in 2D, simple
// cubic in 3D. Nodes sit at cell centres, origin + R (k + 1/2) dx, so a box
// [0, L] holds L/dx nodes per side and the cells tile it exactly.
#include <vector>

#include "perifrac/geometry/region.hpp"

namespace perifrac {

struct LatticeSpec {
  int dimension = 2;
  double spacing = 1;
  double angle_rad = 0;  // 2D rotation of the lattice axes
  Vec3 origin = Vec3::Zero();
};

// Nodes inside `region`; throws std::invalid_argument if the region is unbounded.
std::vector<Vec3> fill_region(const Region& region, const LatticeSpec& lattice);

}  // namespace perifrac
