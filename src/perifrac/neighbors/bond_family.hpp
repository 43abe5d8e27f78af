#pragma once
// Bond families of the total-Lagrangian solid, built once from reference
// positions and stored as CSR. A bond i-j appears in both families; each half
// is updated only by its own point, so sweeps need no atomics. Both halves see
// bit-identical stretches and therefore break in the same step.
#include <cstdint>
#include <vector>

#include "perifrac/core/types.hpp"

namespace perifrac {

struct BondFamilies {
  std::vector<std::int64_t> offset;  // size points + 1
  std::vector<Index> partner;
  std::vector<float> weight;  // omega(|xi|) * beta (partial-volume share); V_j is applied in the loop
  std::vector<std::uint8_t> intact;  // 1 intact, 0 broken (irreversible)
  // |xi| = (X_j - X_i).norm() of each bond half, computed once by the bond build: the sweeps
  // would otherwise take a square root for it per bond and pass, and they are bound by the
  // sqrt/div unit (docs/performance.md). Empty in the precracks' cut lists, which no sweep reads.
  std::vector<double> length;
  // The peak stretch each bond has reached: only where a material softens
  // (fracture_law: bilinear), else empty.
  std::vector<float> peak_stretch;
  // Each bond's tensile stretch at the end of the in-situ phase (0 where it was compressed),
  // from which the fracture criterion counts (in_situ: fracture_reference: in_situ); empty
  // before then and otherwise.
  std::vector<float> in_situ_stretch;

  std::size_t points() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::size_t bonds() const { return partner.size(); }
  std::size_t bytes() const {
    return offset.capacity() * sizeof(std::int64_t) + partner.capacity() * sizeof(Index) +
           weight.capacity() * sizeof(float) + intact.capacity() + length.capacity() * sizeof(double) +
           (peak_stretch.capacity() + in_situ_stretch.capacity()) * sizeof(float);
  }
};

struct Precrack;  // fwd

struct BondBuildOptions {
  double horizon = 0;
  double spacing = 0;
  double lattice_angle_rad = 0;  // 2D: the lattice frame, for the partial-volume cells
  bool partial_volumes = true;
};

// Share of the lattice cell (side `spacing`, axis-aligned in the lattice frame)
// centred at offset xi that lies inside the ball of radius `horizon`.
template <int D>
double partial_volume_share(const Vec<D>& xi_lattice_frame, double horizon, double spacing);

}  // namespace perifrac
