#pragma once
// A uniform grid of cells of side >= the search radius. Points are binned once;
// a radius query visits the 3^D cells around the query point.
#include <vector>

#include "perifrac/core/types.hpp"

namespace perifrac {

template <int D>
class CellGrid {
 public:
  CellGrid(const std::vector<Vec<D>>& points, double cell_size);

  // Linear cell index of a position (clamped into the grid).
  long cell_of(const Vec<D>& p) const;
  // Order that sorts the points by cell (stable: ties keep their input order).
  std::vector<Index> sorted_order() const;

  // Calls visit(j) for every point j with |points[j] - p| <= radius (radius <= cell size).
  template <typename Visit>
  void for_each_within(const Vec<D>& p, double radius, Visit&& visit) const;

  long cells() const { return static_cast<long>(cell_start_.size()) - 1; }

 private:
  const std::vector<Vec<D>>& points_;
  double cell_size_;
  Vec<D> lower_;
  Eigen::Matrix<long, D, 1> dims_;
  std::vector<long> cell_start_;  // CSR over cells
  std::vector<Index> cell_points_;
};

template <int D>
template <typename Visit>
void CellGrid<D>::for_each_within(const Vec<D>& p, double radius, Visit&& visit) const {
  Eigen::Matrix<long, D, 1> centre;
  for (int d = 0; d < D; ++d) {
    long c = static_cast<long>(std::floor((p[d] - lower_[d]) / cell_size_));
    centre[d] = c;
  }
  const double radius2 = radius * radius;
  Eigen::Matrix<long, D, 1> offset = Eigen::Matrix<long, D, 1>::Constant(-1);
  while (true) {
    long linear = 0;
    bool inside = true;
    for (int d = D - 1; d >= 0; --d) {
      const long c = centre[d] + offset[d];
      if (c < 0 || c >= dims_[d]) inside = false;
      linear = linear * dims_[d] + c;
    }
    if (inside) {
      for (long k = cell_start_[linear]; k < cell_start_[linear + 1]; ++k) {
        const Index j = cell_points_[k];
        if ((points_[j] - p).squaredNorm() <= radius2) visit(j);
      }
    }
    int d = 0;
    while (d < D && offset[d] == 1) offset[d++] = -1;
    if (d == D) break;
    ++offset[d];
  }
}

}  // namespace perifrac
