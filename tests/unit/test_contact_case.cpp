// Contact through the case file: the `contact` section (defaults, round trip, errors
// naming the key) and two blocks colliding in a simulation.
#include <gtest/gtest.h>

#include <cmath>

#include "perifrac/app/simulation.hpp"
#include "perifrac/contact/contact_forces.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

// ---- the case file and the simulation ----

const char* kTwoBlocks = R"(dimension: 2
discretization:
  spacing: 0.001
materials:
  m:
    density: 1000
    youngs_modulus: 1e9
    poisson_ratio: 0.25
bodies:
  - name: a
    material: m
    region: {box: {min: [0, 0], max: [0.01, 0.01]}}
  - name: b
    material: m
    region: {box: {min: [0.0105, 0], max: [0.02, 0.01]}}
    initial_velocity: [-5, 0]
time:
  steps: 400
)";

TEST(Contact, CaseSectionDefaultsAndRoundTrip) {
  const CaseSpec off = read_case_text(kTwoBlocks, "case.yaml");
  EXPECT_FALSE(off.contact.enabled);
  EXPECT_EQ(read_case_text(resolved_case_yaml(off), "r.yaml").contact.enabled, false);
  const CaseSpec on = read_case_text(std::string(kTwoBlocks) + "contact: {}\n", "case.yaml");
  EXPECT_TRUE(on.contact.enabled);
  EXPECT_EQ(on.contact.distance_factor, 0.9);
  EXPECT_EQ(on.contact.stiffness, 15);
  EXPECT_EQ(on.contact.skin_factor, 0.5);
  EXPECT_FALSE(on.contact.self_contact);
  const CaseSpec set = read_case_text(kTwoBlocks, "case.yaml",
                                      {"contact.distance=0.75", "contact.self_contact=true",
                                       "contact.stiffness=30", "contact.skin=0.25"});
  ASSERT_TRUE(set.contact.enabled);
  const std::string resolved = resolved_case_yaml(set);
  const CaseSpec back = read_case_text(resolved, "case.yaml");
  EXPECT_EQ(back.contact.distance_factor, 0.75);
  EXPECT_EQ(back.contact.stiffness, 30);
  EXPECT_EQ(back.contact.skin_factor, 0.25);
  EXPECT_TRUE(back.contact.self_contact);
  EXPECT_EQ(resolved_case_yaml(back), resolved);
  EXPECT_FALSE(read_case_text(std::string(kTwoBlocks) + "contact:\n", "case.yaml").contact.enabled);
}

TEST(Contact, CaseSectionErrorsNameTheKey) {
  for (const auto& [text, key] : std::vector<std::pair<std::string, std::string>>{
           {"contact: {distance: 0.0009}\n", "contact.distance"},
           {"contact: {distance: 4}\n", "contact.distance"},
           {"contact: {stiffness: -1}\n", "contact.stiffness"},
           {"contact: {skin: 0}\n", "contact.skin"},
           {"contact: {self_contact: 2}\n", "contact.self_contact"},
           {"contact: {radius: 1}\n", "contact.radius"}}) {
    SCOPED_TRACE(text);
    try {
      (void)read_case_text(std::string(kTwoBlocks) + text, "case.yaml");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key);
      EXPECT_EQ(e.line(), 19);
    }
  }
}

// Two free blocks of equal mass collide: momentum is conserved to round-off, the energy
// including the contact potential is conserved to the integrator's error, and most of the
// moving block's momentum passes to the one at rest (all of it for rigid bodies).
TEST(Contact, FreeBlocksCollideConservingMomentumAndEnergy) {
  const CaseSpec spec = read_case_text(std::string(kTwoBlocks) + "contact: {}\n", "case.yaml");
  Simulation<2> sim(spec);
  sim.initialise();
  auto momentum = [&sim] {
    Vec<2> total = Vec<2>::Zero(), b = Vec<2>::Zero();
    const auto& p = sim.points();
    for (std::size_t i = 0; i < sim.real_points(); ++i) {
      const Vec<2> m = p.density[i] * p.volume[i] * p.velocity[i];
      total += m;
      if (p.body[i] == 0) b += m;
    }
    return std::make_pair(total, b);
  };
  const Vec<2> p0 = momentum().first;
  const double e0 = sim.energies().total(), k0 = sim.energies().kinetic;
  double max_momentum_error = 0, max_energy_gain = 0, max_contact = 0;
  for (long s = 0; s < sim.total_steps(); ++s) {
    sim.step();
    max_momentum_error = std::max(max_momentum_error, (momentum().first - p0).norm() / p0.norm());
    const EnergyReport e = sim.energies();
    max_energy_gain = std::max(max_energy_gain, (e.total() - e0) / k0);
    max_contact = std::max(max_contact, e.contact);
  }
  EXPECT_GT(max_contact, 0.0);
  EXPECT_LT(max_momentum_error, 1e-10);
  EXPECT_LT(max_energy_gain, 0.01);
  EXPECT_GT(sim.contact()->min_distance_seen(), 0.5 * spec.spacing);
  EXPECT_LT(momentum().second[0], 0.5 * p0[0]);  // block a took over half the momentum
}

}  // namespace
}  // namespace perifrac
