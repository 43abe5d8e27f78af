#include "perifrac/fluid/fluid_store.hpp"

#include "perifrac/model/field_arrays.hpp"

namespace perifrac {

template <int D>
void FluidPoints<D>::update_volumes() {
  const long n = static_cast<long>(size());
  volume.resize(size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) volume[i] = mass[i] / density[i];
}

template <int D>
void FluidPoints<D>::resize(std::size_t n) {
  for_each_field([n](const char*, auto& values) { resize_zero(values, n); });
}

template <int D>
void FluidPoints<D>::permute(const std::vector<Index>& order) {
  for_each_field([&order](const char*, auto& values) { apply_order(values, order); });
}

template <int D>
std::size_t FluidPoints<D>::bytes() const {
  std::size_t total = 0;
  for_each_field([&total](const char*, const auto& values) { total += bytes_of(values); });
  return total;
}

template struct FluidPoints<2>;
template struct FluidPoints<3>;

}  // namespace perifrac
