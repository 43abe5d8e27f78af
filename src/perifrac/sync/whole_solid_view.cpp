#include "perifrac/sync/whole_solid_view.hpp"

#include <bit>
#include <cstdint>
#include <stdexcept>

namespace perifrac {

template <int D>
WholeSolidView<D>::WholeSolidView(const PointStore<D>& whole, MirrorLayers<D> mirrors,
                                  std::vector<Index> owned_whole, const Communicator& comm)
    : comm_(comm), view_(whole), mirrors_(std::move(mirrors)), owned_whole_(std::move(owned_whole)) {
  // The walls read kinematics, flags, volume, density and damage (and the held fluid the
  // reference positions): the identity and the bond state stay out.
  view_.global_id = {};
  view_.body = {};
  view_.material = {};
  view_.internal_force = {};
  view_.dilatation = {};
  view_.weighted_volume = {};
  const std::vector<std::int64_t> mine(owned_whole_.begin(), owned_whole_.end());
  const std::vector<std::int64_t> all = comm_.all_gather(mine);
  whole_of_record_.assign(all.begin(), all.end());
  if (whole_of_record_.size() != view_.owned)
    throw std::logic_error("whole solid view: the ranks' owned points are not the whole store's");
}

template <int D>
void WholeSolidView<D>::gather(const PointStore<D>& local, bool all_motion) {
  // Doubles travel as their bits (exact copies of the owners' values).
  const std::size_t words = all_motion ? 3 * D + 1 : D;
  const long n = static_cast<long>(owned_whole_.size());
  std::vector<std::int64_t> mine(owned_whole_.size() * words);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    std::int64_t* at = &mine[static_cast<std::size_t>(i) * words];
    const auto put = [&at](double v) { *at++ = std::bit_cast<std::int64_t>(v); };
    for (int d = 0; d < D; ++d) put(local.velocity[i][d]);
    if (!all_motion) continue;
    for (int d = 0; d < D; ++d) put(local.position[i][d]);
    for (int d = 0; d < D; ++d) put(local.force[i][d]);
    put(local.damage[i]);
  }
  const std::vector<std::int64_t> all = comm_.all_gather(mine);
  const long count = static_cast<long>(whole_of_record_.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < count; ++k) {
    const Index w = whole_of_record_[k];
    const std::int64_t* at = &all[static_cast<std::size_t>(k) * words];
    const auto take = [&at]() { return std::bit_cast<double>(*at++); };
    for (int d = 0; d < D; ++d) view_.velocity[w][d] = take();
    if (!all_motion) continue;
    for (int d = 0; d < D; ++d) view_.position[w][d] = take();
    for (int d = 0; d < D; ++d) view_.force[w][d] = take();
    view_.damage[w] = take();
  }
  if (all_motion) mirrors_.update_positions(view_);
  mirrors_.update_velocities(view_);
}

template class WholeSolidView<2>;
template class WholeSolidView<3>;

}  // namespace perifrac
