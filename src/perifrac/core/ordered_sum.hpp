#pragma once
// Sums over points that come out bit for bit the same for any thread count. An OpenMP
// reduction adds the threads' partial sums, and how the points are split among them
// depends on the thread count; floating-point addition is not associative, so the last
// bits did too (the static solver's damping and residual: a checkpoint restarted on
// another thread count drifted from the run never stopped). Here the points are cut into
// blocks of a fixed size, each block summed in index order by one thread, and the block
// sums added in block order.
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace perifrac {

// The N sums of `add(i, sums)` over i in [0, n), where `add` adds point i's terms to its
// std::array<double, N>.
template <std::size_t N, typename Add>
std::array<double, N> ordered_sums(long n, Add add) {
  constexpr long kBlock = 1024;  // large enough to keep the threads busy, small to balance
  const long blocks = (n + kBlock - 1) / kBlock;
  std::vector<std::array<double, N>> partial(static_cast<std::size_t>(blocks));
#pragma omp parallel for schedule(static)
  for (long b = 0; b < blocks; ++b) {
    std::array<double, N> sums{};
    for (long i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) add(i, sums);
    partial[static_cast<std::size_t>(b)] = sums;
  }
  std::array<double, N> total{};
  for (const auto& sums : partial)
    for (std::size_t k = 0; k < N; ++k) total[k] += sums[k];
  return total;
}

}  // namespace perifrac
