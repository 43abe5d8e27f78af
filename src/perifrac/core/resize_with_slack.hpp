#pragma once
// Resizing the per-step arrays whose length follows the neighbour count (families,
// candidates, wall bonds): that count changes by a little every step, and a plain
// resize() past the capacity reallocates to the exact new size, so a slowly growing
// list reallocated (fresh pages from the kernel, a copy of the old contents and a zero
// fill) nearly every step: 15 % of a 3D fluid step. Here growth reserves a quarter more
// and does not copy (the contents are about to be overwritten).
#include <cstddef>
#include <vector>

namespace perifrac {

// v.size() == n afterwards; its old contents are kept only when no reallocation is needed.
template <typename T>
void resize_with_slack(std::vector<T>& v, std::size_t n) {
  if (n > v.capacity()) {
    std::vector<T>().swap(v);
    v.reserve(n + n / 4);
  }
  v.resize(n);
}

}  // namespace perifrac
