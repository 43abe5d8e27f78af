#include "perifrac/coupling/crack_cells.hpp"

#include <algorithm>
#include <cmath>

#include "perifrac/neighbors/cell_grid.hpp"
#include "perifrac/solid/crack_opening.hpp"

namespace perifrac {

template <int D>
void CrackCells<D>::build(const PointStore<D>& points, const BondFamilies& bonds,
                          const BondFamilies& precrack_cut, double spacing) {
  cells.clear();
  const CrackOpening<D> crack = measure_crack_opening(points, bonds, precrack_cut);
  const std::vector<Mat<D>>& F = crack.gradient;
  const double nearest = 1.01 * spacing;
  const bool has_cut = has_precrack_lists(precrack_cut, points.owned);
  auto consider = [&](Index i, Index j) {
    if (j <= i || static_cast<std::size_t>(j) >= points.owned) return;
    const Vec<D> xi = points.reference[j] - points.reference[i];
    const double r = xi.norm();
    if (r > nearest) return;
    Vec<D> n = crack.normal[i] - crack.normal[j];  // each points towards the other face
    if (!(n.norm() > 0)) n = xi;
    n.normalize();
    if (n.dot(xi) < 0) n = -n;
    Cell cell;
    cell.i = i;
    cell.j = j;
    cell.midpoint = points.reference[i] + 0.5 * xi;
    cell.normal = n;
    const Vec<D> Y = points.position[j] - points.position[i];
    cell.opening = (Y - 0.5 * (F[i] + F[j]) * xi).dot(n);
    cell.area = points.volume[i] / spacing * std::abs(n.dot(xi / r));
    cells.push_back(cell);
  };
  for (std::size_t i = 0; i < points.owned; ++i) {
    for (std::int64_t k = bonds.offset[i]; k < bonds.offset[i + 1]; ++k)
      if (!bonds.intact[k]) consider(static_cast<Index>(i), bonds.partner[k]);
    if (has_cut)
      for (std::int64_t k = precrack_cut.offset[i]; k < precrack_cut.offset[i + 1]; ++k)
        consider(static_cast<Index>(i), precrack_cut.partner[k]);
  }
  // One cell per bond, whichever list it came from (a bond cut to half by a precrack's end
  // and then broken appears in both).
  std::sort(cells.begin(), cells.end(),
            [](const Cell& a, const Cell& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  cells.erase(std::unique(cells.begin(), cells.end(),
                          [](const Cell& a, const Cell& b) { return a.i == b.i && a.j == b.j; }),
              cells.end());
}

template <int D>
void CrackCells<D>::update(const PointStore<D>& points, const BondFamilies& bonds, const BondFamilies& precrack_cut,
                           double spacing, std::int64_t broken_count) {
  if (broken_count != built_for || broken_count < 0) {
    build(points, bonds, precrack_cut, spacing);
    built_for = broken_count;
  } else {
    refresh_openings(points, bonds);
  }
}

template <int D>
void CrackCells<D>::refresh_openings(const PointStore<D>& points, const BondFamilies& bonds) {
  std::vector<Index> ends;
  ends.reserve(2 * cells.size());
  for (const Cell& c : cells) {
    ends.push_back(c.i);
    ends.push_back(c.j);
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  std::vector<Mat<D>> F(ends.size());
  const long m = static_cast<long>(ends.size());
#pragma omp parallel for schedule(static)
  for (long e = 0; e < m; ++e) F[e] = intact_deformation_gradient(points, bonds, ends[e]);
  auto gradient = [&](Index i) {
    return F[std::lower_bound(ends.begin(), ends.end(), i) - ends.begin()];
  };
  for (Cell& c : cells) {
    const Vec<D> xi = points.reference[c.j] - points.reference[c.i];
    const Vec<D> Y = points.position[c.j] - points.position[c.i];
    c.opening = (Y - 0.5 * (gradient(c.i) + gradient(c.j)) * xi).dot(c.normal);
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
    force_density[c.j] += push / points.volume[c.j];
    force_density[c.i] -= push / points.volume[c.i];
  }
}

template struct CrackCells<2>;
template struct CrackCells<3>;

}  // namespace perifrac
