#pragma once
// The whole solid as the fluid's walls read it in a distributed run (docs/parallel.md).
// The fluid of points is not divided among the ranks yet: every rank holds it whole and
// advances it exactly as one rank does (the same points, families and sums), so its walls
// must see every solid point, in the whole store's order, with the owners' bits. This view
// is that copy: made from the whole store at set-up (before each rank keeps its share), it
// takes every rank's owned points' motion by one all-gather at each of the two moments
// the walls read it: the velocities before the advance's wall terms, and the positions,
// velocities, damage and forces before the force evaluation's. Mirror images take their
// sources' reflected positions and velocities, as on one rank; the walls read an image's
// damage and acceleration at its root.
#include <vector>

#include "perifrac/bc/mirror_layers.hpp"
#include "perifrac/comm/communicator.hpp"
#include "perifrac/model/point_store.hpp"

namespace perifrac {

template <int D>
class WholeSolidView {
 public:
  // `whole`: the whole store, its real points [0, owned) and its mirror images after, which
  // `mirrors` (the whole store's layers) remakes from their sources at each refresh;
  // `owned_whole`: the whole-store index of each of this rank's owned points, in its local
  // order. Collective.
  WholeSolidView(const PointStore<D>& whole, MirrorLayers<D> mirrors, std::vector<Index> owned_whole,
                 const Communicator& comm);

  const PointStore<D>& store() const { return view_; }
  // Collective: every rank's owned velocities into the view.
  void refresh_velocities(const PointStore<D>& local) { gather(local, false); }
  // Collective: positions, velocities, damage and force densities.
  void refresh(const PointStore<D>& local) { gather(local, true); }

 private:
  void gather(const PointStore<D>& local, bool all_motion);

  const Communicator& comm_;
  PointStore<D> view_;
  MirrorLayers<D> mirrors_;
  std::vector<Index> owned_whole_;      // this rank's owned points, in local order
  std::vector<Index> whole_of_record_;  // every rank's owned points, in rank order
};

}  // namespace perifrac
