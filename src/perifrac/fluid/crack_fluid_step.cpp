#include "perifrac/fluid/crack_fluid_step.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "perifrac/fluid/equation_of_state.hpp"

namespace perifrac {

double crack_cell_pressure(const FluidMaterial& material, double mass, double volume, double bulk_modulus,
                           double cavitation_pressure) {
  const double fill = mass / (tait_density(material, 0.0) * volume);
  return std::max(cavitation_pressure, bulk_modulus * (fill - 1));
}

namespace {

// Calls f(b, C_ab) for the nonzeros of row a of the symmetric compliance.
template <class F>
void for_each_compliance(const CrackStorage& s, std::size_t a, F&& f) {
  if (s.compliance.rows() == 0) return;
  for (Eigen::SparseMatrix<double>::InnerIterator it(s.compliance, static_cast<Eigen::Index>(a)); it; ++it)
    f(static_cast<std::size_t>(it.row()), it.value());
}

// mu = 0: one pressure per connected crack (union-find over the open links). Per component
// r: M_r = its mass and sources, and with one pressure p its cells hold
//   rho_0 [sum V* + p (sum V/K + sum_{a,b in r} C_ab)]  ->  p = (M_r / rho_0 - sum V*) / (...)
CrackFluidStepResult advance_inviscid(const FluidMaterial& material, const CrackFlowNetwork& net,
                                      const CrackStorage& storage, double dt, std::vector<double>& mass,
                                      const std::vector<double>& source,
                                      const std::vector<std::pair<Index, double>>& fixed) {
  const std::size_t n = net.cells();
  const std::vector<double>& volume = storage.volume;
  const std::vector<double>& bulk = storage.bulk_modulus;
  std::vector<std::size_t> root(n);
  std::iota(root.begin(), root.end(), std::size_t{0});
  auto find = [&root](std::size_t a) {
    while (root[a] != a) a = root[a] = root[root[a]];
    return a;
  };
  for (const auto& link : net.links)
    if (link.opening > 0) root[find(link.cells[0])] = find(link.cells[1]);
  auto source_of = [&](std::size_t a) { return source.empty() ? 0.0 : source[a]; };
  std::vector<double> total_mass(n, 0), total_volume(n, 0), softness(n, 0), fixed_pressure(n, 0);
  std::vector<std::uint8_t> has_fixed(n, 0);
  for (const auto& [a, p] : fixed) {
    has_fixed[find(a)] = 1;
    fixed_pressure[find(a)] = p;
  }
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t r = find(a);
    total_mass[r] += mass[a] + dt * source_of(a);
    total_volume[r] += volume[a];
    softness[r] += volume[a] / bulk[a];
    for_each_compliance(storage, a, [&](std::size_t b, double c) {
      if (find(b) == r) softness[r] += c;
    });
  }
  const double rho0 = tait_density(material, 0.0);
  const double p_c = storage.cavitation_pressure;
  CrackFluidStepResult result;
  result.pressure.assign(n, 0.0);
  result.filled.assign(n, 0);
  result.delivered.assign(n, 0.0);
  std::vector<double> component_delivered(n, 0.0);
  std::vector<int> fixed_in_component(n, 0);
  for (const auto& entry : fixed) ++fixed_in_component[find(entry.first)];
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t r = find(a);
    const double p = has_fixed[r] ? fixed_pressure[r]
                                  : std::max(p_c, (total_mass[r] / rho0 - total_volume[r]) / softness[r]);
    double m_new = total_mass[r] * volume[a] / total_volume[r];  // unfilled: spread by volume
    const bool full = p > p_c || has_fixed[r];
    if (full) {
      double held = volume[a] * (1 + p / bulk[a]);
      for_each_compliance(storage, a, [&](std::size_t b, double c) {
        if (find(b) == r) held += c * p;
      });
      m_new = rho0 * held;
    }
    if (has_fixed[r]) {
      result.mass_from_fixed += m_new - mass[a] - dt * source_of(a);
      component_delivered[r] += m_new - mass[a] - dt * source_of(a);
    }
    mass[a] = m_new;
    result.filled[a] = full;
    result.pressure[a] = p;
  }
  for (const auto& entry : fixed) {
    const std::size_t r = find(entry.first);
    result.delivered[entry.first] = component_delivered[r] / fixed_in_component[r];
  }
  return result;
}

}  // namespace

CrackFluidStepResult advance_crack_fluid(const FluidMaterial& material, const CrackFlowNetwork& net,
                                         const CrackStorage& storage, double dt, std::vector<double>& mass,
                                         const std::vector<double>& source,
                                         const std::vector<std::pair<Index, double>>& fixed) {
  const std::size_t n = net.cells();
  const std::vector<double>& volume = storage.volume;
  const std::vector<double>& bulk = storage.bulk_modulus;
  if (mass.size() != n || volume.size() != n || bulk.size() != n || (!source.empty() && source.size() != n) ||
      (storage.compliance.rows() != 0 && static_cast<std::size_t>(storage.compliance.rows()) != n))
    throw std::invalid_argument("crack fluid: masses, sources or storage do not match the cells");
  for (std::size_t a = 0; a < n; ++a)
    if (!(volume[a] > 0) || !(bulk[a] > 0))
      throw std::invalid_argument(fmt::format("crack fluid: a cell with no volume or no bulk modulus (cell {}: V {}, K {})", a, volume[a], bulk[a]));


  if (!(material.mu >= 0)) throw std::invalid_argument("crack fluid: viscosity must be >= 0");
  if (material.mu == 0 || n == 0) return advance_inviscid(material, net, storage, dt, mass, source, fixed);
  if (!(dt > 0)) throw std::invalid_argument("crack fluid: a viscous step needs dt > 0");

  const double rho0 = tait_density(material, 0.0);
  const double p_c = storage.cavitation_pressure;
  std::vector<std::uint8_t> is_fixed(n, 0), filled(n, 0);
  std::vector<double> p(n, p_c);
  for (const auto& [a, value] : fixed) {
    is_fixed[a] = 1;
    p[a] = value;
  }
  for (std::size_t a = 0; a < n; ++a)
    if (!is_fixed[a] && mass[a] >= rho0 * (1 + p_c / bulk[a]) * volume[a]) {
      filled[a] = 1;
      p[a] = crack_cell_pressure(material, mass[a], volume[a], bulk[a], p_c);
    }
  std::vector<double> transmissibility(net.links.size(), 0.0);
  for (std::size_t k = 0; k < net.links.size(); ++k) {
    const auto& link = net.links[k];
    if (link.opening > 0)
      transmissibility[k] = link.opening * link.opening * link.opening * link.width / (12.0 * material.mu * link.length);
  }
  // The fluid's density: its own (at p_c in an unfilled cell).
  auto density = [&](std::size_t a) { return rho0 * (1 + p[a] / bulk[a]); };
  auto link_coefficient = [&](std::size_t k) {
    const auto [a, b] = net.links[k].cells;
    return 0.5 * (density(a) + density(b)) * transmissibility[k];
  };
  auto source_of = [&](std::size_t a) { return source.empty() ? 0.0 : source[a]; };
  auto held_volume = [&](std::size_t a) {  // V_a(p) = V* + (C p)_a
    double v = volume[a];
    for_each_compliance(storage, a, [&](std::size_t b, double c) { v += c * p[b]; });
    return v;
  };

  CrackFluidStepResult result;
  result.delivered.assign(n, 0.0);
  std::vector<double> m_new(n);
  std::vector<Eigen::Index> unknown(n);
  const int max_rounds = 60, max_sweeps = 30;
  for (int round = 0; round < max_rounds; ++round) {
    result.active_set_rounds = round + 1;
    Eigen::Index free_cells = 0;
    for (std::size_t a = 0; a < n; ++a) unknown[a] = filled[a] && !is_fixed[a] ? free_cells++ : -1;
    for (int sweep = 0; sweep < max_sweeps && free_cells > 0; ++sweep) {
      // rho_0 [V* + C p + V* p / K] = m + dt [sum K_ab (p_b - p_a) + Q] for the free cells.
      std::vector<Eigen::Triplet<double>> entries;
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(free_cells);
      for (std::size_t a = 0; a < n; ++a) {
        const Eigen::Index i = unknown[a];
        if (i < 0) continue;
        entries.emplace_back(i, i, rho0 * volume[a] / (bulk[a] * dt));
        rhs[i] = (mass[a] - rho0 * volume[a]) / dt + source_of(a);
        for_each_compliance(storage, a, [&](std::size_t b, double c) {
          if (unknown[b] >= 0)
            entries.emplace_back(i, unknown[b], rho0 * c / dt);
          else
            rhs[i] -= rho0 * c * p[b] / dt;
        });
      }
      for (std::size_t k = 0; k < net.links.size(); ++k) {
        if (transmissibility[k] == 0) continue;
        const auto [a, b] = net.links[k].cells;
        const double K = link_coefficient(k);
        const Eigen::Index i = unknown[a], j = unknown[b];
        if (i >= 0) entries.emplace_back(i, i, K);
        if (j >= 0) entries.emplace_back(j, j, K);
        if (i >= 0 && j >= 0) {
          entries.emplace_back(i, j, -K);
          entries.emplace_back(j, i, -K);
        } else if (i >= 0) {
          rhs[i] += K * p[b];
        } else if (j >= 0) {
          rhs[j] += K * p[a];
        }
      }
      Eigen::SparseMatrix<double> A(free_cells, free_cells);
      A.setFromTriplets(entries.begin(), entries.end());
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
      if (solver.info() != Eigen::Success) throw std::runtime_error("crack fluid: factorisation failed");
      const Eigen::VectorXd solution = solver.solve(rhs);
      double change = 0, scale = 1e-6 * bulk[0];
      for (std::size_t a = 0; a < n; ++a)
        if (unknown[a] >= 0) {
          change = std::max(change, std::abs(solution[unknown[a]] - p[a]));
          p[a] = solution[unknown[a]];
          scale = std::max(scale, std::abs(p[a]));
        }
      if (change <= 1e-10 * scale) break;
    }
    // The masses from the fluxes of these pressures: conservative whatever the sweeps left.
    result.mass_from_fixed = 0;
    result.delivered.assign(n, 0.0);
    for (std::size_t a = 0; a < n; ++a) m_new[a] = is_fixed[a] ? mass[a] : mass[a] + dt * source_of(a);
    for (std::size_t k = 0; k < net.links.size(); ++k) {
      if (transmissibility[k] == 0) continue;
      const auto [a, b] = net.links[k].cells;
      const double flow = dt * link_coefficient(k) * (p[a] - p[b]);  // a -> b
      if (!is_fixed[a]) m_new[a] -= flow;
      if (!is_fixed[b]) m_new[b] += flow;
      if (is_fixed[a] && !is_fixed[b]) {
        result.mass_from_fixed += flow;
        result.delivered[a] += flow;
      }
      if (is_fixed[b] && !is_fixed[a]) {
        result.mass_from_fixed -= flow;
        result.delivered[b] -= flow;
      }
    }
    bool changed = false;
    for (std::size_t a = 0; a < n; ++a) {
      if (is_fixed[a]) continue;
      if (!filled[a] && m_new[a] > rho0 * (1 + p_c / bulk[a]) * held_volume(a) * (1 + 1e-12)) {
        filled[a] = 1;
        p[a] = crack_cell_pressure(material, m_new[a], held_volume(a), bulk[a], p_c);
        changed = true;
      } else if (filled[a] && p[a] < p_c) {
        filled[a] = 0;
        p[a] = p_c;
        changed = true;
      }
    }
    if (!changed) break;
  }
  for (std::size_t a = 0; a < n; ++a) {
    if (is_fixed[a]) {
      const double m_fixed = rho0 * (1 + p[a] / bulk[a]) * held_volume(a);
      result.mass_from_fixed += m_fixed - mass[a];
      result.delivered[a] += m_fixed - mass[a];
      mass[a] = m_fixed;
    } else {
      mass[a] = m_new[a];
      if (!filled[a] || p[a] < p_c) p[a] = p_c;
    }
  }
  result.pressure = std::move(p);
  result.filled = std::move(filled);
  for (std::size_t a = 0; a < n; ++a) result.filled[a] = result.filled[a] || is_fixed[a];
  return result;
}

}  // namespace perifrac
