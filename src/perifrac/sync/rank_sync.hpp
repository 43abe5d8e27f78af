#pragma once
// GhostSync across ranks (a distributed run): at each sync point of the step plan the
// ghosts (other ranks' points that this rank's bonds reach, sync/rank_share.hpp) take
// their owners' values, by the halo plan, one message per neighbour and field.
#include <cstring>
#include <vector>

#include "perifrac/bc/mirror_layers.hpp"
#include "perifrac/comm/communicator.hpp"
#include "perifrac/sync/ghost_sync.hpp"
#include "perifrac/sync/rank_share.hpp"

namespace perifrac {

// ghosts[plan.receive] = owners' field[plan.send]. T is a double, a Vec<D> or a Mat<D> (its
// bytes are its values: Eigen's fixed-size types hold just their coefficients).
template <typename T>
void exchange_ghosts(const Communicator& comm, const HaloPlan& plan, std::vector<T>& field) {
  const std::size_t neighbours = plan.ranks.size();
  std::vector<std::vector<char>> sends(neighbours), receives(neighbours);
  for (std::size_t k = 0; k < neighbours; ++k) {
    sends[k].resize(plan.send[k].size() * sizeof(T));
    for (std::size_t m = 0; m < plan.send[k].size(); ++m)
      std::memcpy(sends[k].data() + m * sizeof(T), &field[plan.send[k][m]], sizeof(T));
    receives[k].resize(plan.receive[k].size() * sizeof(T));
  }
  comm.exchange(plan.ranks, sends, receives);
  for (std::size_t k = 0; k < neighbours; ++k)
    for (std::size_t m = 0; m < plan.receive[k].size(); ++m)
      std::memcpy(static_cast<void*>(&field[plan.receive[k][m]]), receives[k].data() + m * sizeof(T),
                  sizeof(T));
}

// The exchange first, then the mirror images this rank holds (made from their sources,
// which the exchange has just brought up to date).
template <int D>
class RankSync final : public GhostSync<D> {
 public:
  // `ghost_velocities`: whether anything reads a ghost's velocity (the mirror images and
  // the fluid's walls do; the solid's passes read positions only): without, the two
  // velocity exchanges of a step are skipped and ghost velocities are stale.
  RankSync(const Communicator& comm, HaloPlan plan, const MirrorLayers<D>& mirrors, bool ghost_velocities)
      : comm_(comm), plan_(std::move(plan)), mirrors_(mirrors), ghost_velocities_(ghost_velocities) {}
  void positions(PointStore<D>& points) override {
    exchange_ghosts(comm_, plan_, points.position);
    mirrors_.update_positions(points);
  }
  void velocities(PointStore<D>& points) override {
    if (!ghost_velocities_) return;
    exchange_ghosts(comm_, plan_, points.velocity);
    mirrors_.update_velocities(points);
  }
  void solid_state(PointStore<D>& points, SolidForces<D>& solid) override {
    exchange_ghosts(comm_, plan_, points.dilatation);
    solid.for_each_partner_state([this](auto& values) { exchange_ghosts(comm_, plan_, values); });
    solid.copy_state_to_images(points);
  }
  void damage(PointStore<D>& points) override { exchange_ghosts(comm_, plan_, points.damage); }
  // Distributed runs hold no fluid yet (Simulation refuses it).
  void fluid_state(FluidPoints<D>&) override {}
  const HaloPlan& plan() const { return plan_; }

 private:
  const Communicator& comm_;
  HaloPlan plan_;
  const MirrorLayers<D>& mirrors_;
  bool ghost_velocities_;
};

}  // namespace perifrac
