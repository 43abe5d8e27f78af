#include "perifrac/contact/contact_forces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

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

// May points i and j touch, bonds aside? Different bodies, or one body with self-contact;
// never two rigid points (neither moves).
template <int D>
bool may_touch(const PointStore<D>& points, Index i, Index j, bool self_contact) {
  if ((points.flags[i] & kRigid) && (points.flags[j] & kRigid)) return false;
  return self_contact || points.body[i] != points.body[j];
}

}  // namespace

template <int D>
ContactVerletList<D>::ContactVerletList(const ContactParameters& params, std::vector<Index> members)
    : params_(params), members_(std::move(members)) {
  if (!(params.distance > 0) || !(params.skin > 0) || !(params.horizon > 0))
    throw std::invalid_argument("ContactVerletList: distance, skin and horizon must be positive");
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
void ContactVerletList<D>::rebuild(const PointStore<D>& points, const BondFamilies& bonds) {
  const long n = static_cast<long>(members_.size());
  built_at_.resize(members_.size());
  for (long m = 0; m < n; ++m) built_at_[m] = points.position[members_[m]];
  ++builds_;
  find_pairs(points, bonds);
}

template <int D>
void ContactVerletList<D>::restored(const PointStore<D>& points, const BondFamilies& bonds) {
  if (builds_ > 0) find_pairs(points, bonds);
}

template <int D>
void ContactVerletList<D>::find_pairs(const PointStore<D>& points, const BondFamilies& bonds) {
  const long n = static_cast<long>(members_.size());
  offset_.assign(members_.size() + 1, 0);
  partner_.clear();
  bond_.clear();
  if (n == 0) return;

  const double radius = params_.distance + params_.skin;
  // Cells of side d + skin, made coarser (any side >= the radius works) if the members are
  // spread so far apart that the grid would hold many more cells than points.
  Vec<D> lo = built_at_[0], hi = built_at_[0];
  for (const auto& p : built_at_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  double cell = radius;
  const double limit = 8.0 * static_cast<double>(n) + 1024.0;
  while (true) {
    double cells = 1;
    for (int d = 0; d < D; ++d) cells *= std::floor((hi[d] - lo[d]) / cell) + 1;
    if (cells <= limit) break;
    cell *= 2;
  }
  const CellGrid<D> grid(built_at_, cell);
  const bool self = params_.self_contact;
  const Index* member = members_.data();
  std::int64_t* offset = offset_.data();
#pragma omp parallel for schedule(static)
  for (long m = 0; m < n; ++m) {
    const Index i = member[m];
    std::int64_t c = 0;
    grid.for_each_within(built_at_[m], radius, [&](Index k) {
      c += (k != m && may_touch(points, i, member[k], self));
    });
    offset[m + 1] = c;
  }
  for (long m = 0; m < n; ++m) offset[m + 1] += offset[m];
  partner_.resize(static_cast<std::size_t>(offset[n]));
  bond_.assign(static_cast<std::size_t>(offset[n]), -1);
  Index* partner = partner_.data();
  std::int64_t* bond = bond_.data();
  const bool has_bonds = bonds.points() >= points.size();
#pragma omp parallel for schedule(static)
  for (long m = 0; m < n; ++m) {
    const Index i = member[m];
    std::int64_t c = offset[m];
    grid.for_each_within(built_at_[m], radius, [&](Index k) {
      const Index j = member[k];
      if (k == m || !may_touch(points, i, j, self)) return;
      partner[c] = j;
      if (has_bonds && points.body[i] == points.body[j]) {  // the bond, if any, from the lower end
        const Index a = std::min(i, j), b = std::max(i, j);
        for (std::int64_t h = bonds.offset[a]; h < bonds.offset[a + 1]; ++h)
          if (bonds.partner[h] == b) {
            bond[c] = h;
            break;
          }
      }
      ++c;
    });
  }
}

template <int D>
bool ContactVerletList<D>::update(const PointStore<D>& points, const BondFamilies& bonds) {
  if (!needs_rebuild(points)) return false;
  rebuild(points, bonds);
  return true;
}

template <int D>
std::size_t ContactVerletList<D>::bytes() const {
  return members_.capacity() * sizeof(Index) + built_at_.capacity() * sizeof(Vec<D>) +
         offset_.capacity() * sizeof(std::int64_t) + partner_.capacity() * sizeof(Index) +
         bond_.capacity() * sizeof(std::int64_t);
}

namespace {

template <int D>
std::vector<Index> contact_members(const PointStore<D>& points) {
  std::vector<Index> members;
  for (std::size_t i = 0; i < points.owned && i < points.size(); ++i)
    if (!(points.flags[i] & kFictitious)) members.push_back(static_cast<Index>(i));
  return members;
}

}  // namespace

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
  list_.update(points, bonds);
  const long n = static_cast<long>(list_.members().size());
  const Index* member = list_.members().data();
  const std::int64_t* offset = list_.offset().data();
  const Index* partner = list_.partner().data();
  const std::int64_t* bond = list_.bond().data();
  const std::uint8_t* intact = bonds.intact.data();
  const Vec<D>* y = points.position.data();
  const double* V = points.volume.data();
  const std::int32_t* material = points.material.data();
  const ContactLaw* law = laws_.data();
  Vec<D>* force = points.internal_force.data();
  double min2 = params_.distance * params_.distance;  // the smallest r^2 of a touching pair
  long pairs = 0;
#pragma omp parallel for schedule(static) reduction(min : min2) reduction(+ : pairs)
  for (long m = 0; m < n; ++m) {
    const Index i = member[m];
    const Vec<D> yi = y[i];
    const ContactLaw& li = law[material[i]];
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
      pairs += (j > i);
      if (r2 == 0) continue;  // coincident points: no direction to push along
      const double r = std::sqrt(r2);
      const double s =
          contact_pair_scalar(li.stiffness + lj.stiffness, d, 0.5 * (li.horizon + lj.horizon), r) * 0.5;
      f -= (s * V[j]) * Y;
    }
    force[i] += f;
  }
  last_.pairs = pairs;
  last_.min_distance = std::sqrt(min2);
  min_seen_ = std::min(min_seen_, last_.min_distance);
  max_pairs_ = std::max(max_pairs_, pairs);
}

template <int D>
double ContactForces<D>::energy(const PointStore<D>& points, const BondFamilies& bonds) const {
  const long n = static_cast<long>(list_.members().size());
  const Index* member = list_.members().data();
  const std::int64_t* offset = list_.offset().data();
  const Index* partner = list_.partner().data();
  const std::int64_t* bond = list_.bond().data();
  double total = 0;
#pragma omp parallel for schedule(static) reduction(+ : total)
  for (long m = 0; m < n; ++m) {
    const Index i = member[m];
    const ContactLaw& li = laws_[points.material[i]];
    for (std::int64_t c = offset[m]; c < offset[m + 1]; ++c) {
      const Index j = partner[c];
      if (j < i) continue;  // each pair once
      const ContactLaw& lj = laws_[points.material[j]];
      const double d = 0.5 * (li.distance + lj.distance);
      const double r2 = (points.position[j] - points.position[i]).squaredNorm();
      if (r2 >= d * d) continue;
      if (bond[c] >= 0 && bonds.intact[bond[c]]) continue;
      const double gap = d - std::sqrt(r2);
      const double k_ij = 0.5 * (li.stiffness + lj.stiffness);
      total += 0.5 * k_ij * points.volume[i] * points.volume[j] * gap * gap /
               (0.5 * (li.horizon + lj.horizon));
    }
  }
  return total;
}

template <int D>
void ContactForces<D>::add_stiffness(const PointStore<D>& points, std::vector<double>& stiffness) const {
  // The largest point volume of each law among the members.
  std::vector<double> volume(laws_.size(), 0.0);
  for (const Index i : list_.members())
    volume[points.material[i]] = std::max(volume[points.material[i]], points.volume[i]);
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
