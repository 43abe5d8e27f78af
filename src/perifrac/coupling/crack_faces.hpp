#pragma once
// The crack's face points as the crack flow reads them (crack_cells, crack_flow_coupling):
// the ends of every broken (or precrack-cut) nearest-neighbour bond, in the whole store's
// order, with what the cells and the next-step storage read of them. On one rank they come
// straight from the store; in a distributed run every rank's owned faces are gathered to
// every rank (the crack is small beside the solid), so every rank builds the same cells and
// solves the same crack flow, bit for bit the one-rank run's, and loads its own points.
//
// Static data (global id, reference position, crack normal, volume, density, flags) and the
// cells' bonds change only when bonds break: update() gathers them then (the broken count,
// the same on every rank, tells); the motion (position, velocity, internal force, the
// intact deformation gradient F) at every evaluation.
#include <cstdint>
#include <utility>
#include <vector>

#include "perifrac/comm/communicator.hpp"
#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/bond_family.hpp"

namespace perifrac {

template <int D>
struct CrackFaces {
  // One row per face point, sorted by whole-store index.
  std::vector<std::int64_t> serial;     // whole-store index (the one-rank run's point index)
  std::vector<Index> local;             // this rank's index of an owned face, else -1
  std::vector<std::int64_t> global_id;
  std::vector<std::uint8_t> flags;
  std::vector<Vec<D>> reference;
  std::vector<Vec<D>> normal;  // the face's crack normal (solid/crack_opening), 0 if none
  std::vector<double> volume;
  std::vector<double> density;
  // 1 where the point has no intact bond left: a fragment loose in the gap, which the fluid
  // surrounds, so the cells' pressures do not load it (it would be pushed off at p A / m a
  // step with nothing to hold it) and it adds no compliance to its cells.
  std::vector<std::uint8_t> detached;
  std::vector<Vec<D>> position;
  std::vector<Vec<D>> velocity;
  std::vector<Vec<D>> internal_force;
  std::vector<Mat<D>> gradient;  // F over the intact bonds
  // The cells' bonds (rows a < b by whole index), sorted, each once.
  std::vector<std::pair<Index, Index>> cell_bonds;
  std::int64_t built_for = -1;  // the broken count of the last gather of the static data

  std::size_t size() const { return serial.size(); }
  // Collective. The static data when the broken count changed since the last call (or is
  // negative), the motion always. `serial_of_local`: the whole-store index of each local
  // point (empty on one rank: the identity); `real_points`: the whole store's real points
  // (an index beyond is a mirror image, never a cell's end).
  void update(const PointStore<D>& points, const BondFamilies& bonds, const BondFamilies& precrack_cut,
              double spacing, std::int64_t broken_count, const std::vector<Index>& serial_of_local,
              std::int64_t real_points, const Communicator& comm);

 private:
  void gather_static(const PointStore<D>& points, const BondFamilies& bonds, const BondFamilies& precrack_cut,
                     double spacing, const std::vector<Index>& serial_of_local, std::int64_t real_points,
                     const Communicator& comm);
  void gather_motion(const PointStore<D>& points, const BondFamilies& bonds, const Communicator& comm);
  std::vector<Index> owned_faces_;         // this rank's face points (local), in sending order
  std::vector<std::size_t> row_of_record_;  // gathered record k (rank order) -> row
};

}  // namespace perifrac
