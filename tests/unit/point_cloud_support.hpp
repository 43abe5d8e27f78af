#pragma once
// Random point clouds for the neighbour-list tests.
#include <random>
#include <vector>

#include "perifrac/core/types.hpp"

namespace perifrac::testing {

template <int D>
std::vector<Vec<D>> random_cloud(std::size_t n, double side, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, side);
  std::vector<Vec<D>> p(n);
  for (auto& x : p)
    for (int d = 0; d < D; ++d) x[d] = u(rng);
  return p;
}

// Moves every point by a random vector of length below `max_length`.
template <int D>
void displace(std::vector<Vec<D>>& p, double max_length, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (auto& x : p) {
    Vec<D> dir;
    for (int d = 0; d < D; ++d) dir[d] = g(rng);
    x += (max_length * u(rng) / dir.norm()) * dir;
  }
}

}  // namespace perifrac::testing
