#pragma once
// One rank's share of the solid in a distributed run: the points it owns and the ghosts its
// bonds reach, numbered owned first, then ghosts, each group in the order of the whole
// (serial) store, and the halo plan that refreshes the ghosts from their owners.
//
// Why the serial order: a point's family keeps its partners in the order of the serial
// build (only the indices are renumbered), so every per-point sum adds the same terms in
// the same order as on one rank, and a run is bit-identical for any number of ranks.
// Points never migrate (total-Lagrangian bonds), so the share and its halo are built once.
#include <cstddef>
#include <vector>

#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/bond_family.hpp"

namespace perifrac {

// The ghost exchange with each neighbour rank: send[k] (owned points, local indices) go
// to ranks[k], receive[k] (ghosts) come from it, both in the whole store's order, so the
// two sides agree without exchanging indices.
struct HaloPlan {
  std::vector<int> ranks;
  std::vector<std::vector<Index>> send;
  std::vector<std::vector<Index>> receive;
  std::size_t sent_points() const {
    std::size_t total = 0;
    for (const auto& list : send) total += list.size();
    return total;
  }
};

struct RankShare {
  std::vector<Index> whole_of_local;  // owned, then ghosts
  std::vector<Index> local_of_whole;  // -1 where the point is not on this rank
  std::size_t owned = 0;
  HaloPlan halo;
};

// From the whole store's families (every rank builds the same at set-up: the bonds, and the
// bond shares the precracks cut, whose far ends the crack opening reads) and the owner of
// every point.
// Mirror images (symmetry planes) have owner -1 and their immediate source in `source_of`
// (-1 for real points; empty without images): a rank holds the images its bonds reach,
// with their sources and roots, and makes them itself (MirrorSync after the exchange).
RankShare share_points(const std::vector<const BondFamilies*>& families, const std::vector<int>& owner,
                       int rank, int ranks, const std::vector<Index>& source_of = {});

// Keeps only the share: the store becomes owned + ghosts (owned = share.owned), the bonds
// the owned points' families with their partners renumbered; ghosts have no family (their
// owner sweeps it and the halo brings its results).
template <int D>
void keep_share(PointStore<D>& points, BondFamilies& bonds, const RankShare& share);
// The families alone (another CSR on the same points, e.g. the precracks' cut shares).
void keep_share(BondFamilies& families, const RankShare& share);

// The same renumbering for any list of whole-store indices: those on this rank and owned,
// as local indices, in their order (boundary point lists).
std::vector<Index> owned_local_indices(const std::vector<Index>& whole, const RankShare& share);

}  // namespace perifrac
