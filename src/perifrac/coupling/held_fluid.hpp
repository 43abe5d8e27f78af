#pragma once
// A held fluid (hold_pressure: fixed density, at rest) must stay against the solid it
// loads: a crack face that opens by a sizeable share of dx under a held fluid that stays
// put sees a weaker coupling force (the Sneddon aperture error grew with the pressure:
// 0.023 at 1 MPa, 0.043 at 17.5 MPa, dx = 0.1 m). So each held point moves with the solid
// around it: y = y0 + sum w u_s / sum w over the owned solid points within 2 delta of y0
// (u_s = y_s - X_s, w = omega(r/2)); with no solid point there it stays put.
#include <vector>

#include "perifrac/fluid/fluid_system.hpp"
#include "perifrac/model/point_store.hpp"

namespace perifrac {

template <int D>
class HeldFluidFollower {
 public:
  explicit HeldFluidFollower(const FluidSystem<D>& fluid);
  bool empty() const { return !has_held_; }
  // Moves the held points with the solid (the neighbour lists, in the reference
  // configuration, are built on the first call).
  void follow(FluidSystem<D>& fluid, const PointStore<D>& solid);

 private:
  bool has_held_ = false;
  bool built_ = false;
  std::vector<std::int64_t> offset_;
  std::vector<Index> partner_;
  std::vector<double> weight_;
};

}  // namespace perifrac
