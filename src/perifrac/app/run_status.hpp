#pragma once
// The state shown on the progress line and in the final line of a run: broken bonds,
// the largest damage and, with a fluid, the largest fluid pressure.
#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "perifrac/app/simulation.hpp"

namespace perifrac {

template <int D>
std::string run_status(const Simulation<D>& sim) {
  std::string text = fmt::format("broken bonds {}, max damage {:.2f}", sim.broken_bond_halves() / 2,
                                 sim.max_damage());
  if (const auto* fluid = sim.fluid()) {
    const auto& p = fluid->points().pressure;
    if (!p.empty()) text += fmt::format(", max fluid pressure {:.3g} Pa", *std::max_element(p.begin(), p.end()));
  }
  return text;
}

}  // namespace perifrac
