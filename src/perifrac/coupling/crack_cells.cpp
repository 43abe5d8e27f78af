#include "perifrac/coupling/crack_cells.hpp"

#include <algorithm>
#include <cmath>

#include "perifrac/neighbors/cell_grid.hpp"

namespace perifrac {

template <int D>
void CrackCells<D>::build(const PointStore<D>& points, const BondFamilies& bonds,
                          const BondFamilies& precrack_cut, double spacing) {
  update(points, bonds, precrack_cut, spacing, -1, {}, static_cast<std::int64_t>(points.owned),
         Communicator::world());
}

template <int D>
void CrackCells<D>::update(const PointStore<D>& points, const BondFamilies& bonds, const BondFamilies& precrack_cut,
                           double spacing, std::int64_t broken_count, const std::vector<Index>& serial_of_local,
                           std::int64_t real_points, const Communicator& comm) {
  const std::int64_t before = faces.built_for;
  if (real_points < 0) real_points = static_cast<std::int64_t>(points.owned);
  faces.update(points, bonds, precrack_cut, spacing, broken_count, serial_of_local, real_points, comm);
  if (broken_count < 0 || faces.built_for != before)
    build_cells(spacing);
  else
    refresh_openings();
}

template <int D>
void CrackCells<D>::build_cells(double spacing) {
  cells.clear();
  for (const auto& [a, b] : faces.cell_bonds) {
    const Vec<D> xi = faces.reference[b] - faces.reference[a];
    const double r = xi.norm();
    Vec<D> n = faces.normal[a] - faces.normal[b];  // each points towards the other face
    if (!(n.norm() > 0)) n = xi;
    n.normalize();
    if (n.dot(xi) < 0) n = -n;
    Cell cell;
    cell.i = a;
    cell.j = b;
    cell.midpoint = faces.reference[a] + 0.5 * xi;
    cell.normal = n;
    const Vec<D> Y = faces.position[b] - faces.position[a];
    cell.opening = (Y - 0.5 * (faces.gradient[a] + faces.gradient[b]) * xi).dot(n);
    cell.area = faces.volume[a] / spacing * std::abs(n.dot(xi / r));
    cells.push_back(cell);
  }
}

template <int D>
void CrackCells<D>::refresh_openings() {
  for (Cell& c : cells) {
    const Vec<D> xi = faces.reference[c.j] - faces.reference[c.i];
    const Vec<D> Y = faces.position[c.j] - faces.position[c.i];
    c.opening = (Y - 0.5 * (faces.gradient[c.i] + faces.gradient[c.j]) * xi).dot(c.normal);
  }
}

template <int D>
CrackFlowNetwork CrackCells<D>::network(double spacing, double thickness, double min_opening) const {
  CrackFlowNetwork net;
  std::vector<Vec<D>> midpoints;
  for (const Cell& c : cells) {
    net.area.push_back(c.area);
    net.opening.push_back(std::max(c.opening, min_opening));
    midpoints.push_back(c.midpoint);
  }
  if (cells.empty()) return net;
  const double reach = 1.5 * spacing;
  CellGrid<D> grid(midpoints, reach);
  const double width = D == 2 ? thickness : spacing;
  for (std::size_t a = 0; a < cells.size(); ++a)
    grid.for_each_within(midpoints[a], reach, [&](Index b) {
      if (static_cast<std::size_t>(b) <= a) return;
      const double length = (midpoints[b] - midpoints[a]).norm();
      if (!(length > 0)) return;
      net.links.push_back({{static_cast<Index>(a), b}, length, width,
                           0.5 * (net.opening[a] + net.opening[b])});
    });
  return net;
}

template <int D>
void CrackCells<D>::add_pressure_forces(const std::vector<double>& pressure, const PointStore<D>& points,
                                        std::vector<Vec<D>>& force_density) const {
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const Cell& c = cells[k];
    const Vec<D> push = (pressure[k] * c.area) * c.normal;  // on j's face, outwards from the gap
    if (const Index j = faces.local[c.j]; j >= 0 && !faces.detached[c.j]) force_density[j] += push / points.volume[j];
    if (const Index i = faces.local[c.i]; i >= 0 && !faces.detached[c.i]) force_density[i] -= push / points.volume[i];
  }
}

template struct CrackCells<2>;
template struct CrackCells<3>;

}  // namespace perifrac
