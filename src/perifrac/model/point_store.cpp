#include "perifrac/model/point_store.hpp"

#include "perifrac/model/field_arrays.hpp"

namespace perifrac {

template <int D>
void PointStore<D>::resize(std::size_t n) {
  for_each_field([n](const char*, auto& values) { resize_zero(values, n); });
}

template <int D>
void PointStore<D>::permute(const std::vector<Index>& order) {
  for_each_field([&order](const char*, auto& values) { apply_order(values, order); });
}

template <int D>
std::size_t PointStore<D>::bytes() const {
  std::size_t total = 0;
  for_each_field([&total](const char*, const auto& values) { total += bytes_of(values); });
  return total;
}

template struct PointStore<2>;
template struct PointStore<3>;

}  // namespace perifrac
