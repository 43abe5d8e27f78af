#include "perifrac/coupling/crack_flow_coupling.hpp"

#include <algorithm>
#include <limits>
#include <unordered_map>

#include "perifrac/fluid/crack_flow.hpp"
#include "perifrac/fluid/crack_fluid_step.hpp"
#include "perifrac/fluid/equation_of_state.hpp"

namespace perifrac {

template <int D>
std::size_t CrackFlowCoupling<D>::inlet_cell() const {
  std::size_t inlet = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < cells_.cells.size(); ++k) {
    const double d = (to3<D>(cells_.cells[k].midpoint) - options_.inlet).squaredNorm();
    if (d < best) {
      best = d;
      inlet = k;
    }
  }
  return inlet;
}

// Only an open crack conducts and holds fluid: a link to a closed cell (w <= 0) carries
// nothing, so the fluid does not enter a damaged but closed band. With drain_closed_cells a
// closed cell that still holds fluid (it closed after it filled) keeps its links to open
// neighbours, so that fluid leaves it instead of being trapped at a rising pressure. A tiny
// floor keeps the storage of a closed cell positive.
template <int D>
CrackFlowNetwork CrackFlowCoupling<D>::open_network(bool drain_closed_cells) const {
  const double floor = 1e-9 * options_.spacing;
  CrackFlowNetwork net = cells_.network(options_.spacing, options_.thickness, floor);
  auto open = [&](Index a) { return cells_.cells[a].opening > 0; };
  auto holds = [&](Index a) { return drain_closed_cells && !mass_.empty() && mass_[a] > 0; };
  for (auto& link : net.links) {
    const auto [a, b] = link.cells;
    const bool conducts = (open(a) && open(b)) || (open(a) && holds(b)) || (open(b) && holds(a));
    if (!conducts) link.opening = 0;
  }
  return net;
}

template <int D>
void CrackFlowCoupling<D>::evaluate(const PointStore<D>& points, const BondFamilies& bonds,
                                    const BondFamilies& precrack_cut, std::int64_t broken_count) {
  cells_.update(points, bonds, precrack_cut, options_.spacing, broken_count, serial_of_local_, real_points_);
  pressure_.assign(cells_.cells.size(), 0.0);
  if (cells_.cells.empty()) return;
  CrackFlow flow(options_.material, open_network(false), 0.0);
  flow.fix_pressure(static_cast<Index>(inlet_cell()), options_.inlet_pressure.value_or(0.0));
  // One backward-Euler step far longer than the crack's diffusion time: the steady state.
  flow.step(1e6);
  pressure_ = flow.pressure();
}

template <int D>
void CrackFlowCoupling<D>::advance(double dt, const PointStore<D>& points, const BondFamilies& bonds,
                                   const BondFamilies& precrack_cut, std::int64_t broken_count,
                                   const CrackMouths<D>* mouths) {
  mouth_deliveries_.clear();
  fed_mouths_ = 0;
  cells_.update(points, bonds, precrack_cut, options_.spacing, broken_count, serial_of_local_, real_points_);
  const std::size_t n = cells_.cells.size();
  const CrackFaces<D>& faces = cells_.faces;
  auto key = [&faces](const typename CrackCells<D>::Cell& c) {
    return (static_cast<std::uint64_t>(faces.global_id[c.i]) << 32) |
           static_cast<std::uint64_t>(faces.global_id[c.j]);
  };
  mass_.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k)
    if (auto it = mass_by_bond_.find(key(cells_.cells[k])); it != mass_by_bond_.end()) mass_[k] = it->second;
  pressure_.assign(n, 0.0);
  if (n == 0) return;
  const CrackFlowNetwork net = open_network(true);
  const FluidMaterial& fluid = options_.material;
  const CrackStorage storage = next_step_storage(dt);
  bulk_ = storage.bulk_modulus;
  storage_volume_ = storage.volume;
  const std::size_t inlet = inlet_cell();
  std::vector<double> source;
  std::vector<std::pair<Index, double>> fixed;
  if (options_.injection_rate) {
    source.assign(n, 0.0);
    if (!inlet_held_) source[inlet] = *options_.injection_rate * tait_density(fluid, 0.0);
  } else if (options_.inlet_pressure && !inlet_held_) {
    fixed.emplace_back(static_cast<Index>(inlet), *options_.inlet_pressure);
  }
  // Mouths: open cells the fluid's points touch, held at the points' pressure.
  std::vector<std::pair<std::size_t, Vec<D>>> found_mouths;  // (cell, current midpoint)
  if (mouths)
    for (std::size_t k = 0; k < n; ++k) {
      const auto& c = cells_.cells[k];
      if (!(c.opening > 0)) continue;
      const Vec<D> at = 0.5 * (faces.position[c.i] + faces.position[c.j]);
      if (const auto p = mouths->pressure(at)) {
        fixed.emplace_back(static_cast<Index>(k), *p);
        found_mouths.emplace_back(k, at);
      }
    }
  if (dt > 0) {
    std::vector<double> stored;  // the masses before the step, should a mouth's be redone
    if (!found_mouths.empty()) stored = mass_;
    CrackFluidStepResult step = advance_crack_fluid(fluid, net, storage, dt, mass_, source, fixed);
    double injected = source.empty() ? step.mass_from_fixed : dt * source[inlet];
    std::size_t fed_count = 0;
    std::vector<double> delivered(found_mouths.size());
    for (std::size_t k = 0; k < found_mouths.size(); ++k) delivered[k] = step.delivered[found_mouths[k].first];
    if (!found_mouths.empty()) {
      // A mouth cannot give more than its points hold above rho(p_b) (a cell that opens
      // fast at breakdown asked more of the few points at a borehole's wall than they held,
      // and drove them to negative density): such mouths are fed what their points can give
      // (a source) instead of held, and the step is solved again from the same masses.
      std::vector<Vec<D>> at;
      for (const auto& mouth : found_mouths) at.push_back(mouth.second);
      const std::vector<double> can_give = mouths->available(at);
      std::vector<std::uint8_t> fed(found_mouths.size(), 0);
      for (int round = 0; round < 4; ++round) {
        bool more = false;
        for (std::size_t k = 0; k < found_mouths.size(); ++k)
          if (!fed[k] && delivered[k] > can_give[k]) fed[k] = more = true;
        if (!more) break;
        std::vector<double> fed_source = source.empty() ? std::vector<double>(n, 0.0) : source;
        std::vector<std::pair<Index, double>> held(fixed.begin(), fixed.end() - static_cast<long>(found_mouths.size()));
        double fed_mass = 0;
        for (std::size_t k = 0; k < found_mouths.size(); ++k) {
          if (!fed[k]) {
            held.push_back(fixed[fixed.size() - found_mouths.size() + k]);
            continue;
          }
          fed_source[found_mouths[k].first] += can_give[k] / dt;
          fed_mass += can_give[k];
        }
        mass_ = stored;
        step = advance_crack_fluid(fluid, net, storage, dt, mass_, fed_source, held);
        injected = step.mass_from_fixed + fed_mass;
        for (std::size_t k = 0; k < found_mouths.size(); ++k)
          delivered[k] = fed[k] ? can_give[k] : step.delivered[found_mouths[k].first];
      }
      fed_count = static_cast<std::size_t>(std::count(fed.begin(), fed.end(), 1));
    }
    pressure_ = step.pressure;
    filled_ = step.filled;
    injected_mass_ += injected;
    fed_mouths_ = fed_count;
    for (std::size_t k = 0; k < found_mouths.size(); ++k) mouth_deliveries_.emplace_back(found_mouths[k].second, delivered[k]);
  } else {  // the pressures of the stored masses, nothing moves
    filled_.assign(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
      pressure_[k] = crack_cell_pressure(fluid, mass_[k], storage.volume[k], bulk_[k]);
      filled_[k] = pressure_[k] > 0;
    }
    for (const auto& [cell, p] : fixed) pressure_[cell] = p;
  }
  for (std::size_t k = 0; k < n; ++k) mass_by_bond_[key(cells_.cells[k])] = mass_[k];
}

// V_a*: the cell's volume after the next step as the solid would move without the crack's
// pressures (velocity Verlet: y' = y + dt v^(n+1/2) + dt^2 f / rho with the internal force of
// this evaluation; the loads added later, body forces and damping, act away from the crack in
// the cases we run and are left out), and C = dt^2 B^T M^-1 B, the volume the pressures
// themselves open in that step (crack_fluid_step.hpp). Rigid points do not move; a detached
// point (no intact bond) moves but is not pushed.
template <int D>
CrackStorage CrackFlowCoupling<D>::next_step_storage(double dt) const {
  const std::size_t n = cells_.cells.size();
  const FluidMaterial& fluid = options_.material;
  const CrackFaces<D>& faces = cells_.faces;
  const double floor = 1e-9 * options_.spacing;
  CrackStorage storage;
  storage.bulk_modulus.assign(n, fluid.rho0 * fluid.c0 * fluid.c0);
  storage.volume.resize(n);
  auto moves = [&faces](Index row) { return !(faces.flags[row] & kRigid); };
  auto shift = [&](Index row) -> Vec<D> {
    if (!moves(row)) return Vec<D>::Zero();
    return dt * faces.velocity[row] + (dt * dt / faces.density[row]) * faces.internal_force[row];
  };
  // A broken bond along the crack (normal across it) has no area: it stores nothing, but
  // its volume must stay positive.
  const double least_area = 1e-9 * options_.spacing * (D == 2 ? options_.thickness : options_.spacing);
  for (std::size_t a = 0; a < n; ++a) {
    const auto& c = cells_.cells[a];
    const double w = c.opening + (shift(c.j) - shift(c.i)).dot(c.normal);
    storage.volume[a] = std::max(w, floor) * std::max(c.area, least_area);
  }
  if (!(dt > 0)) return storage;
  // Each face point's cells with the sign of its push (+ on j, - on i), keyed by its
  // whole-store index (the one-rank run's point index: the map's order, and so the order
  // in which the triplets' duplicates are summed, is the same at any rank count).
  std::unordered_map<Index, std::vector<std::pair<std::size_t, double>>> by_point;
  for (std::size_t a = 0; a < n; ++a) {
    by_point[static_cast<Index>(faces.serial[cells_.cells[a].j])].emplace_back(a, 1.0);
    by_point[static_cast<Index>(faces.serial[cells_.cells[a].i])].emplace_back(a, -1.0);
  }
  std::vector<Eigen::Triplet<double>> entries;
  for (const auto& [point, list] : by_point) {
    const auto& first = cells_.cells[list.front().first];
    const Index row = list.front().second > 0 ? first.j : first.i;
    if (!moves(row) || faces.detached[row]) continue;  // the pressures do not push it
    const double inverse_mass = 1.0 / (faces.density[row] * faces.volume[row]);
    for (const auto& [a, sa] : list)
      for (const auto& [b, sb] : list) {
        const auto &ca = cells_.cells[a], &cb = cells_.cells[b];
        entries.emplace_back(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b),
                             dt * dt * inverse_mass * sa * sb * ca.area * cb.area * ca.normal.dot(cb.normal));
      }
  }
  storage.compliance.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  storage.compliance.setFromTriplets(entries.begin(), entries.end());
  return storage;
}

template <int D>
void CrackFlowCoupling<D>::add_loads(const PointStore<D>& points, std::vector<Vec<D>>& force) const {
  if (!pressure_.empty()) cells_.add_pressure_forces(pressure_, points, force);
}

template <int D>
std::vector<double> CrackFlowCoupling<D>::point_pressure(std::size_t points) const {
  std::vector<double> out(points, 0.0);
  const CrackFaces<D>& faces = cells_.faces;
  for (std::size_t k = 0; k < cells_.cells.size(); ++k) {
    const auto& c = cells_.cells[k];
    for (const Index row : {c.i, c.j})
      if (const Index i = faces.local[row]; i >= 0) out[i] = std::max(out[i], pressure_[k]);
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

template <int D>
double CrackFlowCoupling<D>::stored_mass() const {
  double m = 0;  // in cell order (every stored cell is a cell: broken bonds stay broken)
  for (double mass : mass_) m += mass;
  return m;
}

template <int D>
double CrackFlowCoupling<D>::stored_volume() const {
  return stored_mass() / tait_density(options_.material, 0.0);
}

template <int D>
double CrackFlowCoupling<D>::injected_volume() const {
  return injected_mass_ / tait_density(options_.material, 0.0);
}

template <int D>
double CrackFlowCoupling<D>::compressed_volume() const {
  double v = 0;
  for (std::size_t k = 0; k < storage_volume_.size() && k < pressure_.size(); ++k)
    v += storage_volume_[k] * pressure_[k] / bulk_[k];
  return v;
}

template <int D>
double CrackFlowCoupling<D>::inlet_pressure() const {
  return pressure_.empty() ? 0.0 : pressure_[inlet_cell()];
}

template <int D>
double CrackFlowCoupling<D>::inlet_opening() const {
  return cells_.cells.empty() ? 0.0 : cells_.cells[inlet_cell()].opening;
}

template <int D>
double CrackFlowCoupling<D>::crack_reach() const {
  double reach = 0;
  for (const auto& c : cells_.cells) reach = std::max(reach, (to3<D>(c.midpoint) - options_.inlet).norm());
  return reach;
}

template <int D>
double CrackFlowCoupling<D>::fluid_reach() const {
  double reach = 0;
  for (std::size_t k = 0; k < cells_.cells.size(); ++k) {
    const bool holds = filled_.size() == cells_.cells.size() ? filled_[k] != 0 : pressure_[k] > 0;
    if (holds) reach = std::max(reach, (to3<D>(cells_.cells[k].midpoint) - options_.inlet).norm());
  }
  return reach;
}

template class CrackFlowCoupling<2>;
template class CrackFlowCoupling<3>;

}  // namespace perifrac
