#include "perifrac/fluid/crack_flow.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <stdexcept>

#include "perifrac/fluid/equation_of_state.hpp"

namespace perifrac {

CrackFlow::CrackFlow(const FluidMaterial& material, CrackFlowNetwork network, double p_initial)
    : material_(material), net_(std::move(network)), p_(net_.cells(), p_initial), fixed_(net_.cells(), 0) {
  if (!(material_.mu > 0)) throw std::invalid_argument("crack flow needs a viscosity mu > 0");
  for (const auto& link : net_.links)
    if (link.cells[0] < 0 || link.cells[1] < 0 || static_cast<std::size_t>(link.cells[0]) >= net_.cells() ||
        static_cast<std::size_t>(link.cells[1]) >= net_.cells() || !(link.length > 0))
      throw std::invalid_argument("crack flow link with a bad cell or a non-positive length");
}

void CrackFlow::fix_pressure(Index a, double p) {
  fixed_[a] = 1;
  p_[a] = p;
}

double CrackFlow::density(Index a) const { return tait_density(material_, p_[a]); }

double CrackFlow::transmissibility(std::size_t k) const {
  const auto& link = net_.links[k];
  return link.opening * link.opening * link.opening * link.width / (12.0 * material_.mu * link.length);
}

double CrackFlow::compressibility_mass(Index a, double p) const {
  const double rho = tait_density(material_, p);
  return net_.opening[a] * net_.area[a] * rho / (material_.n * (p - material_.p_b + material_.tait_b()));
}

double CrackFlow::link_mass_flux(std::size_t k) const {
  const auto [a, b] = net_.links[k].cells;
  const double rho = 0.5 * (density(a) + density(b));
  return rho * transmissibility(k) * (p_[a] - p_[b]);
}

double CrackFlow::stored_mass() const {
  double m = 0;
  for (std::size_t a = 0; a < net_.cells(); ++a)
    if (!fixed_[a]) m += density(static_cast<Index>(a)) * net_.opening[a] * net_.area[a];
  return m;
}

void CrackFlow::step(double dt, const std::vector<double>& source) {
  const std::size_t n = net_.cells();
  std::vector<double> mass_old(n);
  for (std::size_t a = 0; a < n; ++a)
    mass_old[a] = density(static_cast<Index>(a)) * net_.opening[a] * net_.area[a];
  // Picard: the densities in the storage and in the links from the last iterate.
  const int sweeps = 3;
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    for (std::size_t a = 0; a < n; ++a) {
      const auto i = static_cast<Eigen::Index>(a);
      if (fixed_[a]) {  // p_a = p_fixed: an identity row (its links go to the others' rhs)
        entries.emplace_back(i, i, 1.0);
        rhs[i] = p_[a];
        continue;
      }
      const double c = compressibility_mass(static_cast<Index>(a), p_[a]);
      const double m_now = density(static_cast<Index>(a)) * net_.opening[a] * net_.area[a];
      entries.emplace_back(i, i, c / dt);
      rhs[i] = (mass_old[a] - m_now + c * p_[a]) / dt + (source.empty() ? 0.0 : source[a]);
    }
    for (std::size_t k = 0; k < net_.links.size(); ++k) {
      const auto [a, b] = net_.links[k].cells;
      const double K = 0.5 * (density(a) + density(b)) * transmissibility(k);
      const auto i = static_cast<Eigen::Index>(a), j = static_cast<Eigen::Index>(b);
      if (!fixed_[a]) entries.emplace_back(i, i, K);
      if (!fixed_[b]) entries.emplace_back(j, j, K);
      if (!fixed_[a] && !fixed_[b]) {
        entries.emplace_back(i, j, -K);
        entries.emplace_back(j, i, -K);
      } else if (!fixed_[a]) {
        rhs[i] += K * p_[b];
      } else if (!fixed_[b]) {
        rhs[j] += K * p_[a];
      }
    }
    Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    if (solver.info() != Eigen::Success) throw std::runtime_error("crack flow: factorisation failed");
    const Eigen::VectorXd p = solver.solve(rhs);
    for (std::size_t a = 0; a < n; ++a) p_[a] = p[static_cast<Eigen::Index>(a)];
  }
  // The reservoir's share this step: what the fixed cells' links carried into the rest.
  for (std::size_t k = 0; k < net_.links.size(); ++k) {
    const auto [a, b] = net_.links[k].cells;
    if (fixed_[a] && !fixed_[b]) from_fixed_ += dt * link_mass_flux(k);
    if (fixed_[b] && !fixed_[a]) from_fixed_ -= dt * link_mass_flux(k);
  }
}

}  // namespace perifrac
