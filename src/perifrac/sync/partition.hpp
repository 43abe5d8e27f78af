#pragma once
// Which rank owns each point of a distributed run: recursive coordinate bisection by
// Zoltan (Debian libtrilinos-zoltan-dev) on the reference positions, each point weighted
// by its bonds (the cost of its two passes), so every rank has about the same work. The
// owners do not change the result of a run (sync/rank_share.hpp keeps every sum in its
// serial order), only its balance.
#include <vector>

#include "perifrac/comm/communicator.hpp"
#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/bond_family.hpp"

namespace perifrac {

// The owner of each point of `points` (every rank holds the same whole store at set-up;
// its real points [0, owned) are partitioned, its mirror images get -1); all 0 on one
// rank. Collective.
template <int D>
std::vector<int> partition_points(const PointStore<D>& points, const BondFamilies& bonds,
                                  const Communicator& comm);

}  // namespace perifrac
