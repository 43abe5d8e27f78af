#include "perifrac/model/point_store.hpp"

namespace perifrac {

namespace {
template <typename T>
void apply_order(std::vector<T>& values, const std::vector<Index>& order) {
  std::vector<T> reordered(values.size());
  for (std::size_t k = 0; k < order.size(); ++k) reordered[k] = values[order[k]];
  values.swap(reordered);
}
template <typename T>
std::size_t bytes_of(const std::vector<T>& values) {
  return values.capacity() * sizeof(T);
}
}  // namespace

template <int D>
void PointStore<D>::permute(const std::vector<Index>& order) {
  apply_order(global_id, order);
  apply_order(body, order);
  apply_order(material, order);
  apply_order(flags, order);
  apply_order(reference, order);
  apply_order(position, order);
  apply_order(velocity, order);
  apply_order(force, order);
  apply_order(internal_force, order);
  apply_order(volume, order);
  apply_order(density, order);
  apply_order(damage, order);
  apply_order(dilatation, order);
  apply_order(weighted_volume, order);
}

template <int D>
std::size_t PointStore<D>::bytes() const {
  return bytes_of(global_id) + bytes_of(body) + bytes_of(material) + bytes_of(flags) +
         bytes_of(reference) + bytes_of(position) + bytes_of(velocity) + bytes_of(force) +
         bytes_of(internal_force) + bytes_of(volume) + bytes_of(density) + bytes_of(damage) +
         bytes_of(dilatation) + bytes_of(weighted_volume);
}

template struct PointStore<2>;
template struct PointStore<3>;

}  // namespace perifrac
