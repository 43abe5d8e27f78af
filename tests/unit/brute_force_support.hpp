#pragma once
// Brute-force references for the neighbour and contact lists, written from the definitions
// (every pair, a distance test, the pairing rules as docs/models.md states them) and sharing
// no code with the production lists they check (no cell grid, no candidate filter, no
// may-touch helper).
#include <algorithm>
#include <utility>
#include <vector>

#include "perifrac/core/types.hpp"
#include "perifrac/model/point_store.hpp"

namespace perifrac::reference {

// The fluid families by definition: for each i, every j != i with |y_j - y_i| <= radius,
// in ascending order of j.
template <int D>
std::vector<std::vector<Index>> brute_force_families(const std::vector<Vec<D>>& positions, double radius) {
  const std::size_t n = positions.size();
  std::vector<std::vector<Index>> out(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      double r2 = 0;
      for (int d = 0; d < D; ++d) r2 += (positions[j][d] - positions[i][d]) * (positions[j][d] - positions[i][d]);
      if (r2 <= radius * radius) out[i].push_back(static_cast<Index>(j));
    }
  return out;
}

// The contact pairs by definition (contact_forces.hpp): every pair i < j of `members`
// closer than `radius` whose points may touch, bonds aside: not both rigid, and of
// different bodies unless self-contact is on. Sorted.
template <int D>
std::vector<std::pair<Index, Index>> brute_force_contact_pairs(const PointStore<D>& points,
                                                              const std::vector<Index>& members,
                                                              double radius, bool self_contact) {
  std::vector<std::pair<Index, Index>> out;
  for (const Index a : members)
    for (const Index b : members) {
      if (!(a < b)) continue;
      const bool both_rigid = (points.flags[a] & kRigid) != 0 && (points.flags[b] & kRigid) != 0;
      const bool same_body = points.body[a] == points.body[b];
      if (both_rigid || (same_body && !self_contact)) continue;
      double r2 = 0;
      for (int d = 0; d < D; ++d) {
        const double y = points.position[b][d] - points.position[a][d];
        r2 += y * y;
      }
      if (r2 < radius * radius) out.emplace_back(a, b);
    }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace perifrac::reference
