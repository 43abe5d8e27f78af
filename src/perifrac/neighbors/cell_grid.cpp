#include "perifrac/neighbors/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace perifrac {

template <int D>
CellGrid<D>::CellGrid(const std::vector<Vec<D>>& points, double cell_size)
    : points_(points), cell_size_(cell_size) {
  Vec<D> upper;
  if (points.empty()) {
    lower_.setZero();
    upper.setZero();
  } else {
    lower_ = points.front();
    upper = points.front();
    for (const auto& p : points) {
      lower_ = lower_.cwiseMin(p);
      upper = upper.cwiseMax(p);
    }
  }
  long total = 1;
  for (int d = 0; d < D; ++d) {
    dims_[d] = std::max(1L, static_cast<long>(std::floor((upper[d] - lower_[d]) / cell_size)) + 1);
    total *= dims_[d];
  }
  std::vector<long> count(static_cast<std::size_t>(total) + 1, 0);
  std::vector<long> cell(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    cell[i] = cell_of(points[i]);
    ++count[cell[i] + 1];
  }
  std::partial_sum(count.begin(), count.end(), count.begin());
  cell_start_ = count;
  cell_points_.resize(points.size());
  std::vector<long> fill(count.begin(), count.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i)
    cell_points_[fill[cell[i]]++] = static_cast<Index>(i);
}

template <int D>
long CellGrid<D>::cell_of(const Vec<D>& p) const {
  long linear = 0;
  for (int d = D - 1; d >= 0; --d) {
    long c = static_cast<long>(std::floor((p[d] - lower_[d]) / cell_size_));
    c = std::clamp(c, 0L, dims_[d] - 1);
    linear = linear * dims_[d] + c;
  }
  return linear;
}

template <int D>
std::vector<Index> CellGrid<D>::sorted_order() const {
  return cell_points_;  // binned in input order within each cell: a stable sort by cell
}

template class CellGrid<2>;
template class CellGrid<3>;

}  // namespace perifrac
