#pragma once
// Which points the fluid sees as walls (issue 18; docs/coupling.md, "Walls at another
// spacing"). A solid body on the fluid's own lattice is its own wall, point for point, as
// the paper has it. A body on another lattice is, with `resample`, seen through wall
// samples: the nodes of the fluid's lattice inside each of its points' reference cells,
// each of the fluid's cell volume, moving rigidly with the point whose cell holds it and
// handing it its reaction. The fluid next to such a wall then sees the lattice it would see
// next to a wall of its own spacing (the hydrostatic tank with walls at 1.5 dx: pressure
// error 0.07 using the solid's points directly, 0.004 on one lattice). With `region` the
// samples also fill the nodes of the body's region that no point's cell holds (where a
// curved surface cuts the cells: a borehole wall), each moving with the nearest point of
// the body, so the wall the fluid sees is the region's surface, not the cells' staircase.
// With `none` every solid point is a wall with its own volume (wall_sampling: solid_points).
#include <cstdint>
#include <vector>

#include "perifrac/core/types.hpp"
#include "perifrac/geometry/region.hpp"
#include "perifrac/model/point_store.hpp"
#include "perifrac/solid/body_lattice.hpp"

namespace perifrac {

struct LatticeFrame {
  double spacing = 0;
  double angle_deg = 0;  // 2D rotation
  Vec3 origin = Vec3::Zero();
  bool operator==(const LatticeFrame&) const = default;
};

enum class WallResampling { none, cells, region };

template <int D>
struct WallSamples {
  std::vector<Index> parent;     // the solid point each wall point moves with
  std::vector<Vec<D>> offset;    // y_wall = y_parent + offset (zero for a point itself)
  std::vector<double> volume;    // V of the wall point [m^3]
  std::vector<double> rest;      // distance of a fluid point at rest next to it [m]
  std::size_t real_count = 0;    // [0, real_count): of real solid points; beyond: of images
  bool resampled = false;        // some body is seen through samples
  std::size_t size() const { return parent.size(); }
};

// The wall points of every solid point (real ones first, then the mirror images from
// solid.owned on), in solid-index order. bodies[b]: body b's lattice and regions[b] its
// region; fluid: the fluid's lattice. A real point's samples are the nodes in its cell that
// also lie in its body's region: where the body's surface does not follow its cells (a
// curved borehole wall), a cell reaches beyond the region, and a sample there could sit on
// a fluid point (an image's samples are not filtered: its region is the mirror image's).
// `region` adds, to the real points, the region's nodes that no cell holds (images keep
// their cells' samples).
template <int D>
WallSamples<D> sample_walls(const PointStore<D>& solid, const std::vector<BodyLattice>& bodies,
                            const std::vector<RegionPtr>& regions, const LatticeFrame& fluid,
                            double thickness, WallResampling resampling);

}  // namespace perifrac
