// Contact forces (contact/contact_forces): the pair force law, its exact antisymmetry,
// the Verlet list against brute force and its rebuild rule, which pairs may touch
// (bodies, bonds, self-contact, rigid and fictitious points) and the stable-step bound.
// The case file's `contact` section and a collision: test_contact_case.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "perifrac/app/simulation.hpp"
#include "contact_support.hpp"
#include "perifrac/contact/contact_forces.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"
#include "brute_force_support.hpp"

namespace perifrac {
namespace {

// The contact members are the store's owned points [0, owned).
template <int D>
PointStore<D>& owning(PointStore<D>& points, std::size_t owned) {
  points.owned = owned;
  return points;
}

// Bonds i-j (both halves), intact.
BondFamilies bonds_between(std::size_t n, const std::vector<std::pair<Index, Index>>& pairs) {
  std::vector<std::vector<Index>> rows(n);
  for (const auto& [i, j] : pairs) {
    rows[i].push_back(j);
    rows[j].push_back(i);
  }
  BondFamilies b;
  b.offset.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    b.offset[i + 1] = b.offset[i] + static_cast<std::int64_t>(rows[i].size());
    for (const Index j : rows[i]) {
      b.partner.push_back(j);
      b.weight.push_back(1.0f);
      b.intact.push_back(1);
    }
  }
  return b;
}

ContactParameters params(bool self_contact = false) {
  ContactParameters c;
  c.distance = 0.9;
  c.skin = 0.5;
  c.horizon = 3.0;
  c.self_contact = self_contact;
  return c;
}

// Contact laws of stiffness k at the distance and horizon of params().
std::vector<ContactLaw> laws(std::initializer_list<double> stiffness) {
  std::vector<ContactLaw> out;
  for (const double k : stiffness) out.push_back({k, params().distance, params().horizon});
  return out;
}

template <int D>
void zero_forces(PointStore<D>& p) {
  for (auto& f : p.internal_force) f.setZero();
}

// ---- the force law ----

TEST(Contact, TwoPointsZeroBeyondDistanceRepulsiveInside) {
  const double k = 2.5e3;
  for (const double r : {2.0, 1.2, 0.95, 0.9, 0.899, 0.8, 0.6, 0.3}) {
    SCOPED_TRACE(r);
    PointStore<2> p = make_points<2>({Vec<2>(0, 0), Vec<2>(r, 0)}, {0, 1});
    const BondFamilies bonds = no_bonds(2);
    ContactForces<2> contact(params(), laws({k}), owning(p, 2));
    contact.add_forces(p, bonds);
    const ContactParameters c = params();
    if (r >= c.distance) {
      EXPECT_EQ(p.internal_force[0], Vec<2>::Zero());
      EXPECT_EQ(p.internal_force[1], Vec<2>::Zero());
      EXPECT_EQ(contact.energy(p, bonds), 0.0);
      EXPECT_EQ(contact.last().pairs, 0);
      EXPECT_EQ(contact.last().min_distance, c.distance);
      continue;
    }
    // f_0 = -k (d - r)/delta V_1 along -x (away from point 1); f_1 the opposite.
    const double expected = k * (c.distance - r) / c.horizon * kVolume;
    EXPECT_NEAR(p.internal_force[0][0], -expected, 1e-14 * expected);
    EXPECT_EQ(p.internal_force[0][1], 0.0);
    EXPECT_GT(p.internal_force[1][0], 0.0);
    EXPECT_EQ(p.internal_force[1][0], -p.internal_force[0][0]);  // bitwise
    EXPECT_EQ(contact.last().pairs, 1);
    EXPECT_NEAR(contact.last().min_distance, r, 1e-15);
    const double u = 0.5 * k * kVolume * kVolume * std::pow(c.distance - r, 2) / c.horizon;
    EXPECT_NEAR(contact.energy(p, bonds), u, 1e-14 * u);
  }
}

TEST(Contact, ForceIsMinusTheGradientOfTheEnergy) {
  const double k = 7.0, r = 0.7, h = 1e-6;
  auto energy_at = [&](double x) {
    PointStore<2> p = make_points<2>({Vec<2>(0, 0), Vec<2>(x, 0)}, {0, 1});
    const BondFamilies bonds = no_bonds(2);
    ContactForces<2> contact(params(), laws({k}), owning(p, 2));
    contact.add_forces(p, bonds);
    return std::make_pair(contact.energy(p, bonds), p.internal_force[1][0] * kVolume);
  };
  const double numeric = -(energy_at(r + h).first - energy_at(r - h).first) / (2 * h);
  const double force = energy_at(r).second;
  EXPECT_NEAR(force, numeric, 1e-6 * std::abs(force));
}

TEST(Contact, PairForcesExactlyAntisymmetricInAnyDirectionAndMaterial) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Vec<3> a(u(rng), u(rng), u(rng));
    Vec<3> dir(u(rng), u(rng), u(rng));
    const Vec<3> b = a + (0.85 * (0.5 + 0.5 * std::abs(u(rng))) / dir.norm()) * dir;
    PointStore<3> p = make_points<3>({a, b}, {0, 1});
    p.material[1] = 1;  // different stiffness: k_ij is still symmetric
    const BondFamilies bonds = no_bonds(2);
    ContactForces<3> contact(params(), laws({3.0, 11.0}), owning(p, 2));
    contact.add_forces(p, bonds);
    for (int d = 0; d < 3; ++d) EXPECT_EQ(p.internal_force[0][d], -p.internal_force[1][d]);
    EXPECT_LT(p.internal_force[0].dot(b - a), 0.0);  // repulsive
  }
}

TEST(Contact, TotalForceOfACloudVanishes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 6.0);
  std::vector<Vec<3>> at;
  std::vector<int> body;
  for (int i = 0; i < 400; ++i) {
    at.emplace_back(u(rng), u(rng), u(rng));
    body.push_back(i % 3);
  }
  PointStore<3> p = make_points<3>(at, body);
  const BondFamilies bonds = no_bonds(at.size());
  ContactForces<3> contact(params(), laws({5.0}), owning(p, at.size()));
  contact.add_forces(p, bonds);
  ASSERT_GT(contact.last().pairs, 10);
  Vec<3> total = Vec<3>::Zero();
  double scale = 0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    total += p.internal_force[i] * p.volume[i];
    scale += p.internal_force[i].norm() * p.volume[i];
  }
  EXPECT_LT(total.norm(), 1e-14 * scale);
}

// ---- which pairs may touch ----

TEST(Contact, SameBodyPairsOnlyWithSelfContactAndNeverWhileBonded) {
  const std::vector<Vec<2>> at = {Vec<2>(0, 0), Vec<2>(0.5, 0)};
  {  // one body, no self-contact: nothing
    PointStore<2> p = make_points<2>(at, {0, 0});
    const BondFamilies bonds = no_bonds(2);
    ContactForces<2> contact(params(false), laws({1.0}), owning(p, 2));
    contact.add_forces(p, bonds);
    EXPECT_EQ(contact.list().pairs(), 0u);
    EXPECT_EQ(p.internal_force[0], Vec<2>::Zero());
  }
  {  // self-contact, bonded: a candidate, but the bond acts, not contact
    PointStore<2> p = make_points<2>(at, {0, 0});
    BondFamilies bonds = bonds_between(2, {{0, 1}});
    ContactForces<2> contact(params(true), laws({1.0}), owning(p, 2));
    contact.add_forces(p, bonds);
    EXPECT_EQ(contact.list().pairs(), 1u);
    EXPECT_EQ(contact.list().bond()[0], 0);  // the half in point 0's family
    EXPECT_EQ(contact.list().bond()[1], 1);  // point 1's own half (both break together)
    EXPECT_EQ(p.internal_force[0], Vec<2>::Zero());
    EXPECT_EQ(contact.energy(p, bonds), 0.0);
    // The bond breaks (both halves): contact takes over, without a rebuild.
    bonds.intact.assign(bonds.intact.size(), 0);
    zero_forces(p);
    contact.add_forces(p, bonds);
    EXPECT_EQ(contact.rebuilds(), 1);
    EXPECT_LT(p.internal_force[0][0], 0.0);
    EXPECT_EQ(p.internal_force[1][0], -p.internal_force[0][0]);
    EXPECT_GT(contact.energy(p, bonds), 0.0);
  }
  {  // self-contact, never bonded (e.g. across a precrack): contact
    PointStore<2> p = make_points<2>(at, {0, 0});
    const BondFamilies bonds = no_bonds(2);
    ContactForces<2> contact(params(true), laws({1.0}), owning(p, 2));
    contact.add_forces(p, bonds);
    EXPECT_EQ(contact.list().bond()[0], -1);
    EXPECT_LT(p.internal_force[0][0], 0.0);
  }
  {  // different bodies with self-contact on: contact (a bond cannot exist)
    PointStore<2> p = make_points<2>(at, {0, 1});
    const BondFamilies bonds = no_bonds(2);
    ContactForces<2> contact(params(true), laws({1.0}), owning(p, 2));
    contact.add_forces(p, bonds);
    EXPECT_LT(p.internal_force[0][0], 0.0);
  }
}

TEST(Contact, RigidPointsPushButTwoRigidPointsDoNot) {
  const std::vector<Vec<2>> at = {Vec<2>(0, 0), Vec<2>(0.5, 0), Vec<2>(0, 0.5)};
  PointStore<2> p = make_points<2>(at, {0, 1, 2});
  p.flags[0] = kRigid;
  p.flags[2] = kRigid;
  const BondFamilies bonds = no_bonds(3);
  ContactForces<2> contact(params(), laws({1.0}), owning(p, 3));
  contact.add_forces(p, bonds);
  EXPECT_EQ(contact.list().pairs(), 2u);  // 0-1 and 1-2; not the rigid pair 0-2
  EXPECT_GT(p.internal_force[1][0], 0.0);
  EXPECT_LT(p.internal_force[1][1], 0.0);
  EXPECT_EQ(p.internal_force[0][1], 0.0);  // no push from rigid point 2
  EXPECT_LT(p.internal_force[0][0], 0.0);  // the reaction on the rigid point is recorded
}

TEST(Contact, FictitiousAndMirrorPointsTakeNoPart) {
  const std::vector<Vec<2>> at = {Vec<2>(0, 0), Vec<2>(0.5, 0), Vec<2>(0, 0.5)};
  PointStore<2> p = make_points<2>(at, {0, 1, 1});
  p.flags[1] = kFictitious;  // flagged
  const BondFamilies bonds = no_bonds(3);
  ContactForces<2> contact(params(), laws({1.0}), owning(p, 2));  // point 2 is beyond real_count
  contact.add_forces(p, bonds);
  EXPECT_EQ(contact.list().members().size(), 1u);
  EXPECT_EQ(contact.list().pairs(), 0u);
  for (const auto& f : p.internal_force) EXPECT_EQ(f, Vec<2>::Zero());
}

// ---- the Verlet list ----

template <int D>
std::vector<std::pair<Index, Index>> contacts_from_list(const ContactVerletList<D>& list,
                                                        const PointStore<D>& p, double radius) {
  std::vector<std::pair<Index, Index>> out;
  const auto& members = list.members();
  for (std::size_t m = 0; m < members.size(); ++m)
    for (std::int64_t c = list.offset()[m]; c < list.offset()[m + 1]; ++c) {
      const Index i = members[m], j = list.partner()[c];
      if (j > i && (p.position[j] - p.position[i]).squaredNorm() < radius * radius)
        out.emplace_back(i, j);
    }
  std::sort(out.begin(), out.end());
  return out;
}

template <int D>
void check_verlet_against_brute_force(bool self_contact, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, D == 2 ? 20.0 : 8.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec<D>> at(D == 2 ? 600 : 700);
  std::vector<int> body(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    for (int d = 0; d < D; ++d) at[i][d] = u(rng);
    body[i] = static_cast<int>(i % 4);
  }
  PointStore<D> p = make_points<D>(at, body);
  for (std::size_t i = 0; i < at.size(); i += 7) p.flags[i] = kRigid;
  const BondFamilies bonds = no_bonds(at.size());
  const ContactParameters c = params(self_contact);
  std::vector<Index> members(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) members[i] = static_cast<Index>(i);
  ContactVerletList<D> list(c, members);
  std::vector<Vec<D>> since(at.size());  // positions at the last rebuild
  long expected_builds = 0;
  for (int step = 0; step < 60; ++step) {
    // Would the list have to be rebuilt? (some point moved more than skin/2 since the last build)
    bool must = step == 0;
    for (std::size_t i = 0; i < at.size() && !must; ++i)
      must = (p.position[i] - since[i]).norm() > 0.5 * c.skin;
    EXPECT_EQ(list.needs_rebuild(p), must);
    if (list.update(p, bonds)) {
      ++expected_builds;
      since = p.position;
      // Right after a build the list is exactly every pair within d + skin.
      EXPECT_EQ(contacts_from_list(list, p, c.distance + c.skin),
                reference::brute_force_contact_pairs(p, members, c.distance + c.skin, self_contact));
    }
    EXPECT_EQ(list.builds(), expected_builds);
    // The list always holds every pair within d.
    EXPECT_EQ(contacts_from_list(list, p, c.distance),
              reference::brute_force_contact_pairs(p, members, c.distance, self_contact));
    for (std::size_t i = 0; i < at.size(); ++i) {  // random motion, a small step each
      if (p.flags[i] & kRigid) continue;
      Vec<D> dir;
      for (int d = 0; d < D; ++d) dir[d] = g(rng);
      p.position[i] += (0.06 * c.skin / dir.norm()) * dir;
    }
  }
  EXPECT_GT(expected_builds, 2);  // the motion was enough to need rebuilds ...
  EXPECT_LT(expected_builds, 30);  // ... but not every step
}

TEST(Contact, VerletListMatchesBruteForce2D) { check_verlet_against_brute_force<2>(false, 1); }
TEST(Contact, VerletListMatchesBruteForce3D) { check_verlet_against_brute_force<3>(false, 2); }
TEST(Contact, VerletListMatchesBruteForceSelfContact) { check_verlet_against_brute_force<2>(true, 3); }

TEST(Contact, RebuildsOnlyWhenAPointMovedMoreThanHalfTheSkin) {
  PointStore<2> p = make_points<2>({Vec<2>(0, 0), Vec<2>(1.5, 0)}, {0, 1});
  const BondFamilies bonds = no_bonds(2);
  ContactForces<2> contact(params(), laws({1.0}), owning(p, 2));
  contact.add_forces(p, bonds);
  EXPECT_EQ(contact.rebuilds(), 1);
  EXPECT_EQ(contact.list().pairs(), 0u);  // 1.5 > d + skin = 1.4
  p.position[1][0] -= 0.24;               // moved 0.24 < skin/2 = 0.25: no rebuild
  contact.add_forces(p, bonds);
  EXPECT_EQ(contact.rebuilds(), 1);
  p.position[0][0] += 0.24;  // each moved less than skin/2; together they approach by 0.48
  contact.add_forces(p, bonds);
  EXPECT_EQ(contact.rebuilds(), 1);
  EXPECT_EQ(contact.last().pairs, 0);  // 1.02 apart: still beyond d, as the skin guarantees
  p.position[1][0] -= 0.02;             // point 1 has now moved 0.26 > skin/2
  contact.add_forces(p, bonds);
  EXPECT_EQ(contact.rebuilds(), 2);
  EXPECT_EQ(contact.list().pairs(), 1u);  // 1.0 apart: within d + skin
}

// ---- the stable step ----

TEST(Contact, StiffnessBoundOnMovingPointsOnly) {
  PointStore<3> p = make_points<3>({Vec<3>(0, 0, 0), Vec<3>(5, 0, 0)}, {0, 1});
  p.flags[1] = kRigid;
  ContactForces<3> contact(params(), laws({4.0}), owning(p, 2));
  std::vector<double> s(2, 1.0);
  contact.add_stiffness(p, s);
  EXPECT_DOUBLE_EQ(s[0], 1.0 + 8 * 4.0 / 3.0 * kVolume);
  EXPECT_EQ(s[1], 1.0);
}

TEST(Contact, MicromodulusIsTheOmegaOnePmbValue) {
  MaterialLaw law;
  law.bulk_modulus = 2e9;
  law.shear_modulus = 1.2e9;
  const double delta = 3e-3;
  EXPECT_DOUBLE_EQ(contact_micromodulus(law, 3, delta, 1.0), 18 * 2e9 / (M_PI * std::pow(delta, 4)));
  EXPECT_DOUBLE_EQ(contact_micromodulus(law, 2, delta, 0.5),
                   12 * (2e9 + 0.4e9) / (M_PI * std::pow(delta, 3) * 0.5));
}

}  // namespace
}  // namespace perifrac
