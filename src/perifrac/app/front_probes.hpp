#pragma once
// The damage_front probe (docs/case-file.md, probes): how far a crack has run from a
// point along a direction. Kept apart from run_case so that it can be unit tested.
#include <algorithm>
#include <cstddef>

#include "perifrac/model/point_store.hpp"

namespace perifrac {

// The largest (X - origin).direction over the real points [0, count) whose damage is at
// least `threshold`, in the reference configuration (the crack path is where the
// material was); 0 when no point is that damaged. `direction` is a unit vector.
template <int D>
double probe_damage_front(const PointStore<D>& points, std::size_t count, const Vec<D>& origin,
                          const Vec<D>& direction, double threshold) {
  double front = 0.0;
  const std::size_t n = std::min(count, points.size());
  for (std::size_t i = 0; i < n; ++i)
    if (points.damage[i] >= threshold)
      front = std::max(front, (points.reference[i] - origin).dot(direction));
  return front;
}

}  // namespace perifrac
