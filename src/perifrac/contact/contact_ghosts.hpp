#pragma once
// Contact across ranks (issue 21): the points of other ranks that a rank's contact members
// may touch, their ghosts of its own. Bodies move freely under contact (a thrown disk
// crosses the domain), so these are not the bond halo's ghosts, which are fixed at set-up:
// at every rebuild of the contact list (decided on every rank at once) each rank sends the
// members that lie within the list's reach of another rank's members' bounding box, with
// what a pair reads of them (global id, volume, law, flags, body); between rebuilds it
// sends their positions, in the same order. Without MPI, or on one rank, there are none.
//
// Why the result cannot depend on the ranks: a pair's force reads only the two points'
// bits, and every row of the list is sorted by the partners' global ids (contact_forces),
// so a member sums the same pairs in the same order however the points are spread.
#include <cstdint>
#include <vector>

#include "perifrac/comm/communicator.hpp"
#include "perifrac/core/types.hpp"
#include "perifrac/model/point_store.hpp"

namespace perifrac {

template <int D>
class ContactGhosts {
 public:
  // Collective. The members of other ranks within `reach` of the box of this rank's
  // members' build positions (`member_built_at[m]` of member `members[m]`), with their
  // build positions; sorted by global id. Replaces the previous ghosts and their plan.
  void gather(const PointStore<D>& points, const std::vector<Index>& members,
              const std::vector<Vec<D>>& member_built_at, double reach, const Communicator& comm);
  // Collective. The ghosts' current positions from their owners (the plan of gather).
  void refresh(const PointStore<D>& points, const std::vector<Index>& members, const Communicator& comm);

  std::size_t size() const { return global_id.size(); }
  std::size_t bytes() const;

  // One entry per ghost.
  std::vector<std::int64_t> global_id;
  std::vector<Vec<D>> built_at;
  std::vector<Vec<D>> position;
  std::vector<double> volume;
  std::vector<std::int32_t> material;
  std::vector<std::int32_t> body;
  std::vector<std::uint8_t> flags;

 private:
  std::vector<int> ranks_;                     // the ranks this one sends to or receives from
  std::vector<std::vector<Index>> send_;       // per rank: member slots m, in sending order
  std::vector<std::vector<std::size_t>> slot_;  // per rank: the ghost of each record received
};

}  // namespace perifrac
