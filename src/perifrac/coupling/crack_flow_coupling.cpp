#include "perifrac/coupling/crack_flow_coupling.hpp"

#include <algorithm>
#include <limits>

#include "perifrac/fluid/crack_flow.hpp"

namespace perifrac {

template <int D>
void CrackFlowCoupling<D>::evaluate(const PointStore<D>& points, const BondFamilies& bonds,
                                    const BondFamilies& precrack_cut) {
  cells_.build(points, bonds, precrack_cut, options_.spacing);
  pressure_.assign(cells_.cells.size(), 0.0);
  if (cells_.cells.empty()) return;
  // Only an open crack conducts and holds fluid: a closed cell (w <= 0) joins nothing. A
  // tiny floor keeps the storage of a barely open cell positive.
  const double floor = 1e-9 * options_.spacing;
  CrackFlowNetwork net = cells_.network(options_.spacing, options_.thickness, floor);
  for (auto& link : net.links) {
    const auto [a, b] = link.cells;
    if (cells_.cells[a].opening <= 0 || cells_.cells[b].opening <= 0) link.opening = 0;
  }
  std::size_t inlet = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < cells_.cells.size(); ++k) {
    const double d = (to3<D>(cells_.cells[k].midpoint) - options_.inlet).squaredNorm();
    if (d < best) {
      best = d;
      inlet = k;
    }
  }
  CrackFlow flow(options_.material, std::move(net), 0.0);
  flow.fix_pressure(static_cast<Index>(inlet), options_.inlet_pressure);
  // One backward-Euler step far longer than the crack's diffusion time: the steady state.
  flow.step(1e6);
  pressure_ = flow.pressure();
}

template <int D>
void CrackFlowCoupling<D>::add_loads(const PointStore<D>& points, std::vector<Vec<D>>& force) const {
  if (!pressure_.empty()) cells_.add_pressure_forces(pressure_, points, force);
}

template <int D>
std::vector<double> CrackFlowCoupling<D>::point_pressure(std::size_t points) const {
  std::vector<double> out(points, 0.0);
  for (std::size_t k = 0; k < cells_.cells.size(); ++k) {
    const auto& c = cells_.cells[k];
    out[c.i] = std::max(out[c.i], pressure_[k]);
    out[c.j] = std::max(out[c.j], pressure_[k]);
  }
  return out;
}

template <int D>
double CrackFlowCoupling<D>::filled_volume() const {
  double v = 0;
  for (std::size_t k = 0; k < cells_.cells.size(); ++k)
    if (pressure_[k] > 0 && cells_.cells[k].opening > 0) v += cells_.cells[k].opening * cells_.cells[k].area;
  return v;
}

template class CrackFlowCoupling<2>;
template class CrackFlowCoupling<3>;

}  // namespace perifrac
