// core/ordered_sum.hpp: the same bits for any thread count, where an OpenMP reduction of
// the same terms differs in its last bits (which made the static solver's damping, and so
// its state, depend on the thread count).
#include <gtest/gtest.h>
#include <omp.h>

#include <array>
#include <cmath>
#include <vector>

#include "perifrac/core/ordered_sum.hpp"

namespace perifrac {
namespace {

TEST(OrderedSum, SameBitsForAnyThreadCount) {
  // Terms of many magnitudes, so that the order of the additions shows in the result.
  std::vector<double> terms(100003);
  for (std::size_t i = 0; i < terms.size(); ++i)
    terms[i] = std::sin(0.37 * static_cast<double>(i)) * std::pow(10.0, static_cast<double>(i % 17) - 8);
  const auto sum_on = [&terms](int threads) {
    omp_set_num_threads(threads);
    return ordered_sums<2>(static_cast<long>(terms.size()), [&terms](long i, auto& sum) {
      sum[0] += terms[static_cast<std::size_t>(i)];
      sum[1] += terms[static_cast<std::size_t>(i)] * terms[static_cast<std::size_t>(i)];
    });
  };
  const std::array<double, 2> one = sum_on(1);
  for (int threads : {2, 3, 7}) {
    const std::array<double, 2> other = sum_on(threads);
    EXPECT_EQ(other[0], one[0]) << threads << " threads";
    EXPECT_EQ(other[1], one[1]) << threads << " threads";
  }
  omp_set_num_threads(1);
  double serial = 0;  // the sum to round-off
  for (double t : terms) serial += t;
  EXPECT_NEAR(one[0], serial, 1e-12 * std::abs(serial) + 1e-300);
  EXPECT_EQ(ordered_sums<1>(0, [](long, auto&) {})[0], 0.0);
}

}  // namespace
}  // namespace perifrac
