#include "perifrac/fluid/fluid_store.hpp"

#include <type_traits>

namespace perifrac {

template <int D>
void FluidPoints<D>::update_volumes() {
  const long n = static_cast<long>(size());
  volume.resize(size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) volume[i] = mass[i] / density[i];
}

template <int D>
void FluidPoints<D>::permute(const std::vector<Index>& order) {
  auto apply = [&order](auto& values) {
    std::remove_reference_t<decltype(values)> reordered(values.size());
    for (std::size_t k = 0; k < order.size(); ++k) reordered[k] = values[order[k]];
    values.swap(reordered);
  };
  apply(global_id);
  apply(flags);
  apply(position);
  apply(velocity);
  apply(mass);
  apply(density);
  apply(volume);
  apply(pressure);
}

template <int D>
std::size_t FluidPoints<D>::bytes() const {
  return global_id.capacity() * sizeof(std::int64_t) + flags.capacity() +
         (position.capacity() + velocity.capacity()) * sizeof(Vec<D>) +
         (mass.capacity() + density.capacity() + volume.capacity() + pressure.capacity()) *
             sizeof(double);
}

template struct FluidPoints<2>;
template struct FluidPoints<3>;

}  // namespace perifrac
