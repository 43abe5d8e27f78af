#include "perifrac/coupling/wall_sampling.hpp"

#include <cmath>
#include <numbers>

namespace perifrac {

namespace {

// Rotation of a 2D lattice frame (identity in 3D, where lattices are not rotated).
template <int D>
Mat<D> rotation(double angle_deg) {
  Mat<D> r = Mat<D>::Identity();
  if constexpr (D == 2) {
    const double a = angle_deg * std::numbers::pi / 180.0;
    r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  }
  return r;
}

// The fluid lattice's nodes inside the reference cell of side dx (frame `to_cell`) centred
// at x: half-open in every axis, so that cells tiling a region share no node.
template <int D>
void nodes_in_cell(const Vec<D>& x, double dx, const Mat<D>& cell_rotation, const LatticeFrame& fluid,
                   const Mat<D>& fluid_rotation, std::vector<Vec<D>>& out) {
  out.clear();
  const Vec<D> origin = from3<D>(fluid.origin);
  const double h = fluid.spacing;
  // The cell's corners in the fluid frame bound the node indices to try.
  Vec<D> lo = Vec<D>::Constant(1e300), hi = Vec<D>::Constant(-1e300);
  for (int corner = 0; corner < (1 << D); ++corner) {
    Vec<D> c;
    for (int d = 0; d < D; ++d) c[d] = ((corner >> d) & 1) ? 0.5 * dx : -0.5 * dx;
    const Vec<D> local = fluid_rotation.transpose() * (x + cell_rotation * c - origin);
    lo = lo.cwiseMin(local);
    hi = hi.cwiseMax(local);
  }
  long k_lo[3] = {0, 0, 0}, k_hi[3] = {0, 0, 0};
  for (int d = 0; d < D; ++d) {
    k_lo[d] = static_cast<long>(std::floor(lo[d] / h - 0.5)) - 1;
    k_hi[d] = static_cast<long>(std::ceil(hi[d] / h - 0.5)) + 1;
  }
  const double tolerance = 1e-9 * std::min(dx, h);
  for (long kz = k_lo[2]; kz <= k_hi[2]; ++kz)
    for (long ky = k_lo[1]; ky <= k_hi[1]; ++ky)
      for (long kx = k_lo[0]; kx <= k_hi[0]; ++kx) {
        const long k[3] = {kx, ky, kz};
        Vec<D> local;
        for (int d = 0; d < D; ++d) local[d] = (static_cast<double>(k[d]) + 0.5) * h;
        const Vec<D> node = origin + fluid_rotation * local;
        const Vec<D> in_cell = cell_rotation.transpose() * (node - x);
        bool inside = true;
        for (int d = 0; d < D && inside; ++d)
          inside = in_cell[d] >= -0.5 * dx - tolerance && in_cell[d] < 0.5 * dx - tolerance;
        if (inside) out.push_back(node);
      }
}

}  // namespace

template <int D>
WallSamples<D> sample_walls(const PointStore<D>& solid, const std::vector<BodyLattice>& bodies,
                            const std::vector<RegionPtr>& regions, const LatticeFrame& fluid,
                            double thickness, bool resample) {
  WallSamples<D> walls;
  const double fluid_volume =
      D == 3 ? std::pow(fluid.spacing, 3) : fluid.spacing * fluid.spacing * thickness;
  const Mat<D> fluid_rotation = rotation<D>(fluid.angle_deg);
  std::vector<Vec<D>> nodes;
  for (std::size_t i = 0; i < solid.size(); ++i) {
    if (i == solid.owned) walls.real_count = walls.size();
    const BodyLattice& body = bodies[solid.body[i]];
    const LatticeFrame own{body.spacing, body.angle_deg, body.origin};
    const Index p = static_cast<Index>(i);
    // The point is its own wall; so is an irregular body's, which has no cells to sample.
    if (!resample || own == fluid || body.irregular) {
      walls.parent.push_back(p);
      walls.offset.push_back(Vec<D>::Zero());
      walls.volume.push_back(solid.volume[i]);
      walls.rest.push_back(0.5 * (fluid.spacing + body.spacing));
      continue;
    }
    walls.resampled = true;
    nodes_in_cell<D>(solid.reference[i], body.spacing, rotation<D>(body.angle_deg), fluid,
                     fluid_rotation, nodes);
    const Region* region = i < solid.owned && solid.body[i] < static_cast<int>(regions.size())
                               ? regions[solid.body[i]].get()
                               : nullptr;
    for (const Vec<D>& node : nodes) {
      if (region && !region->contains(to3<D>(node), D, 1e-9 * fluid.spacing)) continue;
      walls.parent.push_back(p);
      walls.offset.push_back(node - solid.reference[i]);
      walls.volume.push_back(fluid_volume);
      walls.rest.push_back(fluid.spacing);
    }
  }
  if (solid.owned >= solid.size()) walls.real_count = walls.size();
  return walls;
}

template WallSamples<2> sample_walls<2>(const PointStore<2>&, const std::vector<BodyLattice>&,
                                        const std::vector<RegionPtr>&, const LatticeFrame&, double,
                                        bool);
template WallSamples<3> sample_walls<3>(const PointStore<3>&, const std::vector<BodyLattice>&,
                                        const std::vector<RegionPtr>&, const LatticeFrame&, double,
                                        bool);

}  // namespace perifrac
