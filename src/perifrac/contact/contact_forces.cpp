#include "perifrac/contact/contact_forces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "perifrac/core/exact_sum.hpp"
#include "perifrac/neighbors/cell_grid.hpp"

namespace perifrac {

double contact_micromodulus(const MaterialLaw& law, int dimension, double horizon,
                            double thickness) {
  // c = 4 W_1 / int r dV (docs/models.md, PMB, with omega = 1).
  if (dimension == 3) return 18.0 * law.bulk_modulus / (std::numbers::pi * std::pow(horizon, 4));
  const double kappa = law.bulk_modulus + law.shear_modulus / 3.0;
  return 12.0 * kappa / (std::numbers::pi * std::pow(horizon, 3) * thickness);
}

namespace {

// The contact members: the owned real points (mirror images take no part).
template <int D>
std::vector<Index> contact_members(const PointStore<D>& points) {
  std::vector<Index> members;
  for (std::size_t i = 0; i < points.owned && i < points.size(); ++i)
    if (!(points.flags[i] & kFictitious)) members.push_back(static_cast<Index>(i));
  return members;
}

}  // namespace

template <int D>
ContactVerletList<D>::ContactVerletList(const ContactParameters& params, std::vector<Index> members)
    : params_(params), members_(std::move(members)) {
  if (!(params.distance > 0) || !(params.skin > 0) || !(params.horizon > 0))
    throw std::invalid_argument("ContactVerletList: distance, skin and horizon must be positive");
}

template <int D>
void ContactVerletList<D>::use_owned_points(const PointStore<D>& points) {
  members_ = contact_members(points);
  built_at_.clear();
  offset_.assign(members_.size() + 1, 0);
  partner_.clear();
  bond_.clear();
  builds_ = 0;
}

template <int D>
bool ContactVerletList<D>::needs_rebuild(const PointStore<D>& points) const {
  if (builds_ == 0) return true;
  const long n = static_cast<long>(members_.size());
  const double limit2 = 0.25 * params_.skin * params_.skin;
  const Vec<D>* y = points.position.data();
  const Vec<D>* y0 = built_at_.data();
  const Index* member = members_.data();
  int moved = 0;
#pragma omp parallel for schedule(static) reduction(| : moved)
  for (long m = 0; m < n; ++m)
    if ((y[member[m]] - y0[m]).squaredNorm() > limit2) moved = 1;
  return moved != 0;
}

template <int D>
void ContactVerletList<D>::rebuild(const PointStore<D>& points, const BondFamilies& bonds,
                                   const Communicator& comm) {
  const long n = static_cast<long>(members_.size());
  built_at_.resize(members_.size());
  for (long m = 0; m < n; ++m) built_at_[m] = points.position[members_[m]];
  ++builds_;
  find_pairs(points, bonds, comm);
}

template <int D>
bool ContactVerletList<D>::update(const PointStore<D>& points, const BondFamilies& bonds,
                                  const Communicator& comm) {
  if (comm.any(needs_rebuild(points))) {
    rebuild(points, bonds, comm);
    return true;
  }
  refresh(points, comm);
  return false;
}

template <int D>
void ContactVerletList<D>::restored(const PointStore<D>& points, const BondFamilies& bonds,
                                    const Communicator& comm) {
  if (builds_ > 0) {
    find_pairs(points, bonds, comm);
    refresh(points, comm);
  }
}

template <int D>
void ContactVerletList<D>::refresh(const PointStore<D>& points, const Communicator& comm) {
  ghosts_.refresh(points, members_, comm);
  const std::size_t n = members_.size();
  for (std::size_t m = 0; m < n; ++m) position_[m] = points.position[members_[m]];
  std::copy(ghosts_.position.begin(), ghosts_.position.end(), position_.begin() + static_cast<long>(n));
}

template <int D>
void ContactVerletList<D>::find_pairs(const PointStore<D>& points, const BondFamilies& bonds,
                                      const Communicator& comm) {
  const double radius = params_.distance + params_.skin;
  ghosts_.gather(points, members_, built_at_, radius, comm);
  const std::size_t n = members_.size(), all = n + ghosts_.size();
  // The candidates: members from the store, then the ghosts.
  std::vector<Vec<D>> built(all);
  std::vector<std::int32_t> body(all);
  std::vector<std::uint8_t> flags(all);
  id_.resize(all);
  position_.resize(all);
  volume_.resize(all);
  material_.resize(all);
  for (std::size_t m = 0; m < n; ++m) {
    const Index i = members_[m];
    built[m] = built_at_[m];
    id_[m] = points.global_id[i];
    position_[m] = points.position[i];
    volume_[m] = points.volume[i];
    material_[m] = points.material[i];
    body[m] = points.body[i];
    flags[m] = points.flags[i];
  }
  for (std::size_t g = 0; g < ghosts_.size(); ++g) {
    built[n + g] = ghosts_.built_at[g];
    id_[n + g] = ghosts_.global_id[g];
    position_[n + g] = ghosts_.position[g];
    volume_[n + g] = ghosts_.volume[g];
    material_[n + g] = ghosts_.material[g];
    body[n + g] = ghosts_.body[g];
    flags[n + g] = ghosts_.flags[g];
  }
  offset_.assign(n + 1, 0);
  partner_.clear();
  bond_.clear();
  if (n == 0) {  // every rank takes part in the count, members or not
    pairs_ = static_cast<std::size_t>(comm.sum(0L));
    return;
  }

  // May candidates a and b touch, bonds aside? Different bodies, or one body with
  // self-contact; never two rigid points (neither moves).
  const bool self = params_.self_contact;
  const auto may_touch = [&](std::size_t a, std::size_t b) {
    if ((flags[a] & kRigid) && (flags[b] & kRigid)) return false;
    return self || body[a] != body[b];
  };
  // Cells of side d + skin, made coarser (any side >= the radius works) if the candidates
  // are spread so far apart that the grid would hold many more cells than points.
  Vec<D> lo = built[0], hi = built[0];
  for (const auto& p : built) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  double cell = radius;
  const double limit = 8.0 * static_cast<double>(all) + 1024.0;
  while (true) {
    double cells = 1;
    for (int d = 0; d < D; ++d) cells *= std::floor((hi[d] - lo[d]) / cell) + 1;
    if (cells <= limit) break;
    cell *= 2;
  }
  const CellGrid<D> grid(built, cell);
  std::vector<std::vector<Index>> rows(n);
#pragma omp parallel for schedule(static)
  for (long m = 0; m < static_cast<long>(n); ++m) {
    std::vector<Index>& row = rows[m];
    grid.for_each_within(built[m], radius, [&](Index k) {
      if (k != m && may_touch(static_cast<std::size_t>(m), static_cast<std::size_t>(k))) row.push_back(k);
    });
    std::sort(row.begin(), row.end(), [&](Index a, Index b) { return after(b, a); });
  }
  for (std::size_t m = 0; m < n; ++m) offset_[m + 1] = offset_[m] + static_cast<std::int64_t>(rows[m].size());
  partner_.resize(static_cast<std::size_t>(offset_[n]));
  bond_.assign(static_cast<std::size_t>(offset_[n]), -1);
  const std::size_t with_family = bonds.points();  // the points whose families this rank holds
  long later = 0;  // pairs whose partner comes after the member: each pair once, over ranks
#pragma omp parallel for schedule(static) reduction(+ : later)
  for (long m = 0; m < static_cast<long>(n); ++m) {
    std::int64_t c = offset_[m];
    const Index i = members_[m];
    for (const Index k : rows[m]) {
      partner_[c] = k;
      later += after(k, static_cast<Index>(m));
      // A same-body pair's bond, if any: the half in the member's own family (both halves
      // break together, so each row reads the same intact state; a ghost partner, found by
      // its global id among the family's partners, may be another rank's point).
      if (body[m] == body[k] && static_cast<std::size_t>(i) < with_family) {
        const bool member = static_cast<std::size_t>(k) < n;
        const Index j = member ? members_[k] : -1;
        for (std::int64_t h = bonds.offset[i]; h < bonds.offset[i + 1]; ++h) {
          const Index q = bonds.partner[h];
          if (member ? q == j : points.global_id[q] == id_[k]) {
            bond_[c] = h;
            break;
          }
        }
      }
      ++c;
    }
  }
  pairs_ = static_cast<std::size_t>(comm.sum(later));
}

template <int D>
std::size_t ContactVerletList<D>::bytes() const {
  return members_.capacity() * sizeof(Index) + built_at_.capacity() * sizeof(Vec<D>) +
         ghosts_.bytes() + id_.capacity() * sizeof(std::int64_t) + position_.capacity() * sizeof(Vec<D>) +
         volume_.capacity() * sizeof(double) + material_.capacity() * sizeof(std::int32_t) +
         offset_.capacity() * sizeof(std::int64_t) + partner_.capacity() * sizeof(Index) +
         bond_.capacity() * sizeof(std::int64_t);
}

namespace {

ContactParameters widest(ContactParameters params, const std::vector<ContactLaw>& laws) {
  params.distance = 0;
  params.horizon = 0;
  for (const ContactLaw& law : laws) {
    params.distance = std::max(params.distance, law.distance);
    params.horizon = std::max(params.horizon, law.horizon);
  }
  return params;
}

}  // namespace

template <int D>
ContactForces<D>::ContactForces(ContactParameters params, std::vector<ContactLaw> laws,
                                const PointStore<D>& points)
    : params_(widest(params, laws)), laws_(std::move(laws)),
      list_(params_, contact_members(points)), min_seen_(params_.distance) {
  last_.min_distance = params_.distance;
}

template <int D>
void ContactForces<D>::add_forces(PointStore<D>& points, const BondFamilies& bonds) {
  const Communicator& comm = Communicator::world();
  list_.update(points, bonds, comm);
  const long n = static_cast<long>(list_.members().size());
  const Index* member = list_.members().data();
  const std::int64_t* offset = list_.offset().data();
  const Index* partner = list_.partner().data();
  const std::int64_t* bond = list_.bond().data();
  const std::uint8_t* intact = bonds.intact.data();
  const Vec<D>* y = list_.position().data();  // per candidate
  const double* V = list_.volume().data();
  const std::int32_t* material = list_.material().data();
  const ContactLaw* law = laws_.data();
  Vec<D>* force = points.internal_force.data();
  double min2 = params_.distance * params_.distance;  // the smallest r^2 of a touching pair
  long pairs = 0;
#pragma omp parallel for schedule(static) reduction(min : min2) reduction(+ : pairs)
  for (long m = 0; m < n; ++m) {
    const Vec<D> yi = y[m];
    const ContactLaw& li = law[material[m]];
    Vec<D> f = Vec<D>::Zero();
    for (std::int64_t c = offset[m]; c < offset[m + 1]; ++c) {
      const Index j = partner[c];
      const ContactLaw& lj = law[material[j]];
      const double d = 0.5 * (li.distance + lj.distance);
      const Vec<D> Y = y[j] - yi;
      const double r2 = Y.squaredNorm();
      if (r2 >= d * d) continue;
      if (bond[c] >= 0 && intact[bond[c]]) continue;  // still bonded: the bond acts, not contact
      min2 = std::min(min2, r2);
      pairs += list_.after(j, static_cast<Index>(m));
      if (r2 == 0) continue;  // coincident points: no direction to push along
      const double r = std::sqrt(r2);
      const double s =
          contact_pair_scalar(li.stiffness + lj.stiffness, d, 0.5 * (li.horizon + lj.horizon), r) * 0.5;
      f -= (s * V[j]) * Y;
    }
    force[member[m]] += f;
  }
  last_.pairs = comm.sum(pairs);
  last_.min_distance = std::sqrt(comm.min(min2));
  min_seen_ = std::min(min_seen_, last_.min_distance);
  max_pairs_ = std::max(max_pairs_, last_.pairs);
}

template <int D>
double ContactForces<D>::energy(const PointStore<D>&, const BondFamilies& bonds) const {
  const long n = static_cast<long>(list_.members().size());
  const std::int64_t* offset = list_.offset().data();
  const Index* partner = list_.partner().data();
  const std::int64_t* bond = list_.bond().data();
  const std::vector<Vec<D>>& y = list_.position();
  const std::vector<double>& V = list_.volume();
  const std::vector<std::int32_t>& material = list_.material();
  ExactSum total;  // exact: the same total for any number of ranks and threads
  for (long m = 0; m < n; ++m) {
    const ContactLaw& li = laws_[material[m]];
    for (std::int64_t c = offset[m]; c < offset[m + 1]; ++c) {
      const Index j = partner[c];
      if (!list_.after(j, static_cast<Index>(m))) continue;  // each pair once
      const ContactLaw& lj = laws_[material[j]];
      const double d = 0.5 * (li.distance + lj.distance);
      const double r2 = (y[j] - y[m]).squaredNorm();
      if (r2 >= d * d) continue;
      if (bond[c] >= 0 && bonds.intact[bond[c]]) continue;
      const double gap = d - std::sqrt(r2);
      const double k_ij = 0.5 * (li.stiffness + lj.stiffness);
      total.add(0.5 * k_ij * V[m] * V[j] * gap * gap / (0.5 * (li.horizon + lj.horizon)));
    }
  }
  Communicator::world().sum(total);
  return total.value();
}

template <int D>
void ContactForces<D>::add_stiffness(const PointStore<D>& points, std::vector<double>& stiffness) const {
  // The largest point volume of each law among every rank's members.
  std::vector<double> volume(laws_.size(), 0.0);
  for (const Index i : list_.members())
    volume[points.material[i]] = std::max(volume[points.material[i]], points.volume[i]);
  Communicator::world().max(volume);
  const double partners = static_cast<double>(1 << D);
  for (const Index i : list_.members()) {
    if (points.flags[i] & kRigid) continue;
    const ContactLaw& li = laws_[points.material[i]];
    double bound = 0;
    for (std::size_t l = 0; l < laws_.size(); ++l) {
      if (volume[l] <= 0) continue;  // no member of this law
      const ContactLaw& lj = laws_[l];
      const double k_ij = 0.5 * (li.stiffness + lj.stiffness);
      bound = std::max(bound, k_ij / (0.5 * (li.horizon + lj.horizon)) *
                                  std::max(points.volume[i], volume[l]));
    }
    stiffness[i] += partners * bound;
  }
}

template class ContactVerletList<2>;
template class ContactVerletList<3>;
template class ContactForces<2>;
template class ContactForces<3>;

}  // namespace perifrac
