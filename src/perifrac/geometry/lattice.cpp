#include "perifrac/geometry/lattice.hpp"

#include <cmath>
#include <stdexcept>

namespace perifrac {

std::vector<Vec3> fill_region(const Region& region, const LatticeSpec& lattice) {
  Vec3 lower, upper;
  if (!region.bounds(lower, upper, lattice.dimension))
    throw std::invalid_argument("a body's region must be bounded");
  const double c = std::cos(lattice.angle_rad), s = std::sin(lattice.angle_rad);
  // Lattice-frame box covering the region's bounding box (all corners rotated back).
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (int corner = 0; corner < 8; ++corner) {
    Vec3 p((corner & 1) ? upper[0] : lower[0], (corner & 2) ? upper[1] : lower[1],
           (corner & 4) ? upper[2] : lower[2]);
    p -= lattice.origin;
    const Vec3 local(c * p[0] + s * p[1], -s * p[0] + c * p[1], p[2]);
    lo = lo.cwiseMin(local);
    hi = hi.cwiseMax(local);
  }
  const double dx = lattice.spacing;
  const int dims = lattice.dimension;
  long k_lo[3], k_hi[3];
  for (int d = 0; d < 3; ++d) {
    if (d >= dims) {
      k_lo[d] = k_hi[d] = 0;
      continue;
    }
    k_lo[d] = static_cast<long>(std::floor(lo[d] / dx - 0.5)) - 1;
    k_hi[d] = static_cast<long>(std::ceil(hi[d] / dx - 0.5)) + 1;
  }
  // Membership with a tolerance well below dx so that nodes exactly on a face count.
  const double tolerance = 1e-9 * dx;
  std::vector<Vec3> nodes;
  for (long kz = k_lo[2]; kz <= k_hi[2]; ++kz)
    for (long ky = k_lo[1]; ky <= k_hi[1]; ++ky)
      for (long kx = k_lo[0]; kx <= k_hi[0]; ++kx) {
        const double lx = (static_cast<double>(kx) + 0.5) * dx;
        const double ly = (static_cast<double>(ky) + 0.5) * dx;
        const double lz = dims == 3 ? (static_cast<double>(kz) + 0.5) * dx : 0.0;
        Vec3 p(c * lx - s * ly, s * lx + c * ly, lz);
        p += lattice.origin;
        if (dims == 2) p[2] = 0;
        if (region.contains(p, dims, tolerance)) nodes.push_back(p);
      }
  return nodes;
}

}  // namespace perifrac
