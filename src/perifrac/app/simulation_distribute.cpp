// A distributed run's set-up and its collective pieces (simulation.hpp): every rank builds
// the whole store and its bonds exactly as one rank would, Zoltan assigns the owners, and
// each rank keeps its share (sync/rank_share.hpp); the sync points then exchange the halo.
#include <fmt/format.h>

#include <string>

#include "perifrac/app/simulation.hpp"
#include "perifrac/comm/communicator.hpp"
#include "perifrac/sync/partition.hpp"
#include "perifrac/sync/rank_share.hpp"
#include "perifrac/sync/rank_sync.hpp"

namespace perifrac {

template <int D>
void Simulation<D>::distribute() {
  const Communicator& comm = Communicator::world();
  whole_points_ = static_cast<long>(points_.size());
  const std::vector<int> owner = partition_points(points_, bonds_, comm);
  std::vector<Index> source_of;  // mirror images: their immediate sources
  if (!mirrors_.empty()) {
    source_of.assign(points_.size(), -1);
    for (const auto& [image, source] : mirrors_.sources()) source_of[image] = source;
  }
  RankShare share = share_points({&bonds_, &precrack_cut_}, owner, comm.rank(), comm.size(), source_of);
  // The fluid of points is not divided: every rank advances it whole, as one rank does, its
  // walls reading the whole solid (sync/whole_solid_view.hpp), made here while points_ and
  // mirrors_ are still the whole store's.
  if (fluid_ && !fluid_->empty()) {
    fluid_->divide_work(comm);  // each rank sweeps its share of the families
    const std::vector<Index> owned_whole(share.whole_of_local.begin(),
                                         share.whole_of_local.begin() + static_cast<long>(share.owned));
    wall_view_ = std::make_unique<WholeSolidView<D>>(points_, mirrors_, owned_whole, comm);
  }
  // The images' roots and reflections, renumbered (reflection_signs numbers the images of
  // the whole store).
  const std::vector<std::pair<Index, Index>> roots = mirrors_.roots();
  const std::vector<Vec<D>> signs = mirrors_.reflection_signs();
  std::vector<std::pair<Index, Index>> local_roots;
  std::vector<Vec<D>> local_signs;
  for (std::size_t k = 0; k < roots.size(); ++k)
    if (share.local_of_whole[roots[k].first] >= 0) {
      local_roots.emplace_back(share.local_of_whole[roots[k].first], share.local_of_whole[roots[k].second]);
      local_signs.push_back(signs[k]);
    }
  solid_.set_mirrors(std::move(local_roots), std::move(local_signs));
  mirrors_.keep_share(share.local_of_whole, share.owned);
  boundaries_.keep_owned(share.local_of_whole, share.owned);
  keep_share(points_, bonds_, share);
  keep_share(precrack_cut_, share);
  if (contact_) contact_->use_owned_points(points_);  // its ghosts come at each list build
  serial_index_ = share.whole_of_local;
  halo_points_sent_ = share.halo.sent_points();
  // Ghost velocities are read by the mirror images only (the fluid's walls read the whole
  // solid's view, which takes the owned points' velocities).
  // Decided by the case, the same on every rank: a rank may hold no image at all, and a
  // rank that skipped an exchange its neighbours make would leave them waiting.
  sync_ = std::make_unique<RankSync<D>>(comm, std::move(share.halo), mirrors_, !spec_.symmetry_planes.empty());
}

template <int D>
void Simulation<D>::agree_on_failure(const NumericalError* problem, long serial) const {
  const Communicator& comm = Communicator::world();
  if (!comm.distributed()) {
    if (problem) throw *problem;
    return;
  }
  const double none = 1e300;  // serial indices are below 2^53: exact as doubles
  const double key = problem ? static_cast<double>(serial) : none;
  const double first_key = comm.min(key);
  if (first_key == none) return;
  const int first = comm.min(key == first_key ? comm.rank() : comm.size());
  // "point id, newline, cause" of the first failing rank.
  const std::string text =
      comm.broadcast(problem ? fmt::format("{}\n{}", problem->point(), problem->cause()) : "", first);
  const std::size_t newline = text.find('\n');
  throw NumericalError(step_, time_, std::stol(text.substr(0, newline)), text.substr(newline + 1));
}

template <int D>
long Simulation<D>::total_points() const {
  long total = 0;
  for (const BodySummary& body : body_summaries_) total += body.points;
  return total;
}

template <int D>
long Simulation<D>::bond_pairs() const {
  long total = 0;
  for (const BodySummary& body : body_summaries_) total += body.bonds;
  return total;
}

template <int D>
Vec<D> Simulation<D>::reaction(const ResolvedBoundary<D>& boundary) const {
  std::array<ExactSum, D> sums = boundaries_.reaction(boundary, points_);
  Vec<D> total;
  for (int d = 0; d < D; ++d) {
    Communicator::world().sum(sums[d]);
    total[d] = sums[d].value();
  }
  return total;
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace perifrac
