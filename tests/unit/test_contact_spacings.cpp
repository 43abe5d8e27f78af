// Contact between bodies at two spacings (issue 18): a pair takes the means of the two
// laws' d, delta and k (contact/contact_forces.hpp, ContactLaw).
#include <gtest/gtest.h>

#include <random>

#include "contact_support.hpp"
#include "perifrac/contact/contact_forces.hpp"

namespace perifrac {
namespace {

// Body 1 takes law 1; every point is a contact member.
template <int D>
PointStore<D> two_laws(PointStore<D> p) {
  for (std::size_t i = 0; i < p.size(); ++i) p.material[i] = p.body[i] == 1 ? 1 : 0;
  p.owned = p.size();
  return p;
}

ContactParameters params() {
  ContactParameters c;
  c.skin = 0.25;
  return c;
}

// Two bodies at spacings 1 and 0.5 (issue 18): a pair takes the means of d, delta and k,
// and a cloud of both keeps its momentum to round-off with unequal volumes.
TEST(Contact, PairOfTwoSpacingsTakesTheMeansAndKeepsMomentum) {
  const std::vector<ContactLaw> two = {{3.0, 0.9, 3.0}, {11.0, 0.45, 1.5}};
  {
    const double r = 0.6;  // inside d_ij = 0.675
    PointStore<2> p = two_laws(make_points<2>({Vec<2>(0, 0), Vec<2>(r, 0)}, {0, 1}));
    p.volume[1] = kVolume / 4;
    const BondFamilies bonds = no_bonds(2);
    ContactForces<2> contact(params(), two, p);
    EXPECT_EQ(contact.parameters().distance, 0.9);  // the list reaches the widest d
    contact.add_forces(p, bonds);
    const double d = 0.675, delta = 2.25, k = 7.0;
    EXPECT_NEAR(p.internal_force[0][0], -k * (d - r) / delta * p.volume[1], 1e-14);
    EXPECT_EQ(p.internal_force[0][0] * p.volume[0], -p.internal_force[1][0] * p.volume[1]);
    const double u = 0.5 * k * p.volume[0] * p.volume[1] * (d - r) * (d - r) / delta;
    EXPECT_NEAR(contact.energy(p, bonds), u, 1e-14 * u);
  }
  {  // 0.7 lies outside d_ij = 0.675 although within the coarse body's d = 0.9
    PointStore<2> p = two_laws(make_points<2>({Vec<2>(0, 0), Vec<2>(0.7, 0)}, {0, 1}));
    const BondFamilies bonds = no_bonds(2);
    ContactForces<2> contact(params(), two, p);
    contact.add_forces(p, bonds);
    EXPECT_EQ(p.internal_force[0], Vec<2>::Zero());
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 6.0);
  std::vector<Vec<3>> at;
  std::vector<int> body;
  for (int i = 0; i < 600; ++i) {
    at.emplace_back(u(rng), u(rng), u(rng));
    body.push_back(i % 2);
  }
  PointStore<3> p = two_laws(make_points<3>(at, body));
  for (std::size_t i = 0; i < at.size(); ++i)
    if (body[i] == 1) p.volume[i] = kVolume / 8;
  const BondFamilies bonds = no_bonds(at.size());
  ContactForces<3> contact(params(), two, p);
  contact.add_forces(p, bonds);
  ASSERT_GT(contact.last().pairs, 10);
  Vec<3> total = Vec<3>::Zero();
  double scale = 0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    total += p.internal_force[i] * p.volume[i];
    scale += p.internal_force[i].norm() * p.volume[i];
  }
  EXPECT_LT(total.norm(), 1e-9 * scale);
}

}  // namespace
}  // namespace perifrac
