#pragma once
// GhostSync by mirror images (bc/mirror_layers.hpp): the ghosts are reflections of real
// points across the symmetry planes.
#include "perifrac/bc/mirror_layers.hpp"
#include "perifrac/sync/ghost_sync.hpp"

namespace perifrac {

template <int D>
class MirrorSync final : public GhostSync<D> {
 public:
  explicit MirrorSync(const MirrorLayers<D>& mirrors) : mirrors_(mirrors) {}
  void positions(PointStore<D>& points) override { mirrors_.update_positions(points); }
  void velocities(PointStore<D>& points) override { mirrors_.update_velocities(points); }
  void solid_state(PointStore<D>& points, SolidForces<D>& solid) override {
    solid.copy_state_to_images(points);
  }
  // Images carry no bonds and are never output; the walls take an image's intact share
  // from its root (coupling/wall_coupling.hpp), so there is nothing to copy.
  void damage(PointStore<D>&) override {}
  // The fluid has no images: a symmetry plane's far side holds the user's own fluid.
  void fluid_state(FluidPoints<D>&) override {}

 private:
  const MirrorLayers<D>& mirrors_;
};

}  // namespace perifrac
