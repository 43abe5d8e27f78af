#pragma once
// Operations on one per-point array, for the stores' for_each_field walks.
#include <cstddef>
#include <vector>

#include "perifrac/core/types.hpp"

namespace perifrac {

// The zero of an entry (Eigen's fixed-size types have no zero default).
template <typename T>
T zero_of() {
  if constexpr (requires { T::Zero(); })
    return T::Zero();
  else
    return T{};
}

template <typename T>
void resize_zero(std::vector<T>& values, std::size_t n) {
  values.resize(n, zero_of<T>());
}

// new index k holds old entry order[k]; `order` may pick a subset (a rank's share of the
// points), and the array becomes order.size() long.
template <typename T>
void apply_order(std::vector<T>& values, const std::vector<Index>& order) {
  std::vector<T> reordered(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) reordered[k] = values[order[k]];
  values.swap(reordered);
}

template <typename T>
std::size_t bytes_of(const std::vector<T>& values) {
  return values.capacity() * sizeof(T);
}

}  // namespace perifrac
