#include "perifrac/coupling/wall_sampling.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <unordered_set>

#include "perifrac/geometry/lattice.hpp"
#include "perifrac/neighbors/cell_grid.hpp"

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

// A fluid lattice node's integer coordinates, packed (21 bits each, offset): the key of the
// set of nodes some cell already holds.
template <int D>
std::uint64_t node_key(const Vec<D>& node, const LatticeFrame& fluid, const Mat<D>& fluid_rotation) {
  const Vec<D> local = fluid_rotation.transpose() * (node - from3<D>(fluid.origin));
  std::uint64_t key = 0;
  for (int d = 0; d < D; ++d) {
    const long k = std::lround(local[d] / fluid.spacing - 0.5) + (1L << 20);
    key |= (static_cast<std::uint64_t>(k) & ((1ULL << 21) - 1)) << (21 * d);
  }
  return key;
}

// The real points of one body on a CellGrid, to find a region node's nearest.
template <int D>
class NearestPoint {
 public:
  NearestPoint(const PointStore<D>& solid, int body, double spacing) : reach_(2 * spacing) {
    for (std::size_t i = 0; i < solid.owned; ++i)
      if (solid.body[i] == body) {
        index_.push_back(static_cast<Index>(i));
        reference_.push_back(solid.reference[i]);
      }
    if (!reference_.empty()) grid_.emplace(reference_, reach_);
  }
  // The body's nearest point closer than two spacings (the lower index on a tie), or -1.
  Index operator()(const Vec<D>& x) const {
    Index best = -1;
    if (!grid_) return best;
    double best_d2 = reach_ * reach_;
    grid_->for_each_within(x, reach_, [&](Index k) {
      const double d2 = (reference_[k] - x).squaredNorm();
      if (d2 < best_d2 || (d2 == best_d2 && best >= 0 && index_[k] < best)) {
        best_d2 = d2;
        best = index_[k];
      }
    });
    return best;
  }

 private:
  double reach_;
  std::vector<Index> index_;      // solid index of each of the body's points
  std::vector<Vec<D>> reference_;  // their reference positions (the grid's points)
  std::optional<CellGrid<D>> grid_;
};

}  // namespace

template <int D>
WallSamples<D> sample_walls(const PointStore<D>& solid, const std::vector<BodyLattice>& bodies,
                            const std::vector<RegionPtr>& regions, const LatticeFrame& fluid,
                            double thickness, WallResampling resampling) {
  WallSamples<D> walls;
  const double fluid_volume =
      D == 3 ? std::pow(fluid.spacing, 3) : fluid.spacing * fluid.spacing * thickness;
  const Mat<D> fluid_rotation = rotation<D>(fluid.angle_deg);
  auto resampled = [&](int body) {
    const BodyLattice& lattice = bodies[body];
    const LatticeFrame own{lattice.spacing, lattice.angle_deg, lattice.origin};
    return resampling != WallResampling::none && !(own == fluid) && !lattice.irregular;
  };
  auto region_of = [&](int body) -> const Region* {
    return body < static_cast<int>(regions.size()) ? regions[body].get() : nullptr;
  };
  // Each real point's nodes: those of its cell in its body's region, then (region mode) the
  // region's nodes that no cell holds and that lie nearest to it.
  std::vector<std::vector<Vec<D>>> nodes_of(solid.owned);
  std::vector<std::unordered_set<std::uint64_t>> held_by_cells(bodies.size());
  for (std::size_t i = 0; i < solid.owned; ++i) {
    const int b = solid.body[i];
    if (!resampled(b)) continue;
    nodes_in_cell<D>(solid.reference[i], bodies[b].spacing, rotation<D>(bodies[b].angle_deg), fluid,
                     fluid_rotation, nodes_of[i]);
    const Region* region = region_of(b);
    std::erase_if(nodes_of[i], [&](const Vec<D>& node) {
      return region && !region->contains(to3<D>(node), D, 1e-9 * fluid.spacing);
    });
    if (resampling == WallResampling::region)
      for (const Vec<D>& node : nodes_of[i]) held_by_cells[b].insert(node_key<D>(node, fluid, fluid_rotation));
  }
  if (resampling == WallResampling::region)
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const Region* region = region_of(static_cast<int>(b));
      if (!region || !resampled(static_cast<int>(b))) continue;
      LatticeSpec lattice;
      lattice.dimension = D;
      lattice.spacing = fluid.spacing;
      lattice.angle_rad = fluid.angle_deg * std::numbers::pi / 180.0;
      lattice.origin = fluid.origin;
      const NearestPoint<D> nearest(solid, static_cast<int>(b), bodies[b].spacing);
      for (const Vec3& node3 : fill_region(*region, lattice)) {
        const Vec<D> node = from3<D>(node3);
        if (held_by_cells[b].count(node_key<D>(node, fluid, fluid_rotation))) continue;
        const Index parent = nearest(node);
        if (parent >= 0) nodes_of[parent].push_back(node);
      }
    }
  std::vector<Vec<D>> image_nodes;
  for (std::size_t i = 0; i < solid.size(); ++i) {
    if (i == solid.owned) walls.real_count = walls.size();
    const int b = solid.body[i];
    const Index p = static_cast<Index>(i);
    // The point is its own wall; so is an irregular body's, which has no cells to sample.
    if (!resampled(b)) {
      walls.parent.push_back(p);
      walls.offset.push_back(Vec<D>::Zero());
      walls.volume.push_back(solid.volume[i]);
      walls.rest.push_back(0.5 * (fluid.spacing + bodies[b].spacing));
      continue;
    }
    walls.resampled = true;
    if (i >= solid.owned)
      nodes_in_cell<D>(solid.reference[i], bodies[b].spacing, rotation<D>(bodies[b].angle_deg), fluid,
                       fluid_rotation, image_nodes);
    for (const Vec<D>& node : i < solid.owned ? nodes_of[i] : image_nodes) {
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
                                        WallResampling);
template WallSamples<3> sample_walls<3>(const PointStore<3>&, const std::vector<BodyLattice>&,
                                        const std::vector<RegionPtr>&, const LatticeFrame&, double,
                                        WallResampling);

}  // namespace perifrac
