// Fracture-energy verification: separating a specimen across a plane must
// dissipate G_c per unit area (within 10 %), with the critical stretch the code
// derives from G_c, for every model, dimension and influence function at
// delta = 3 dx.
//
// The specimen is a bar along x cut by the plane x = X0, which lies between two
// lattice columns. The half x < X0 is held, the half x > X0 pulled at a slow
// constant speed along x until no intact bond crosses the plane. The energy the
// broken bonds dissipated is what the supports put in minus what is left:
//     D = W_ext - (K_end - K_0) - U_end,    G_measured = D / A
// (U_0 = 0; K_0 = K_end is the kinetic energy of the pulled half). The balance is
// exact up to the time-integration error, so D does not depend on how the bonds
// break, only on the energy they held.
//
// Why the halves are driven as a whole (every point of each half carries the
// support's velocity) rather than only at their far ends: the energy argument
// behind s_c is the work to break the bonds crossing a plane, and only driven
// halves break exactly those. With elastic halves the crack surface tears at the
// lattice scale: once the shortest crossing bonds have gone, the longer ones pull
// the first column of points across, and bonds between the first and second
// columns break too (even quasi-statically, also with damping and a notch that
// fixes the crack plane). With delta = 3 dx those extra bonds add 5-25 % (PMB,
// LPS with omega = 1 or 1/r) and with the short-ranged Gaussian the crack leaves
// the plane altogether; that is the crack-path roughness of the discretisation,
// not the energy per area of the plane, and it changes from run to run with the
// loading. Driven halves isolate the plane; every point farther than delta from
// it is no_fail as well, so that nothing else could break.
//
// Also fair by construction:
//  * The ligament is bounded by precracks (notches) in the plane that reach
//    deeper than a family (delta plus half a cell diagonal), so every bond that
//    crosses the ligament has both ends in the body: the ligament holds the bulk
//    density of crossing bonds, with no free-surface deficit, and the crack area
//    is the ligament area. The notch tips sit 0.1 dx off every crossing point of
//    a lattice bond (those lie on a 1/12-cell grid), so no bond is cut by a tip
//    tie, and the ligament, a whole number of cells long, holds a whole number of
//    lattice periods.
//  * The stretch of a bond grows by a small fixed amount per step, so a bond
//    breaks at most one step's increment above s_c; the same run at half the
//    speed shows that this overshoot is below a per cent.
//  * LPS is run at nu = 1/3: at nu = 1/4 its dilatation term drops out of the
//    energy (the model becomes pairwise), and the derivation of s_c must get
//    the dilatation part of the separation work right as well.
//
// What remains in the ratio (measured while writing this test):
//  * the lattice error of the crossing-bond sum against the continuum integral
//    the derivation uses (partial-volume family at delta = 3 dx): PMB -6 % (2D)
//    and -9 % (3D) with the narrow Gaussian, within 3 % otherwise. The measured
//    PMB ratios equal these lattice sums to 0.2 %. Deriving s_c from the lattice
//    sum would remove the error but needs the spacing, which make_material_law
//    is not given;
//  * for LPS, points next to the notch faces have a smaller weighted volume m
//    (the precracks cut part of their family), so crossing bonds at the edges of
//    the ligament hold more energy: an edge term ~1/ligament, +2 % in 2D here and
//    +5 % in 3D (3D constant: 1.11, 1.06, 1.05 for ligaments of 4, 8, 12 cells).
//    PMB, whose bond constant does not depend on m, has none.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "case_builder.hpp"
#include "perifrac/app/simulation.hpp"

namespace perifrac::testing {
namespace {

struct FractureCase {
  int dimension;
  SolidModel model;
  InfluenceKind influence;
  FractureSpec::Law law = FractureSpec::Law::brittle;  // bilinear: its work is the brittle bond's
};

// Readable test names in CTest (instead of the parameter's bytes).
void PrintTo(const FractureCase& c, std::ostream* os);

struct SeparationResult {
  double g_ratio = 0;  // G_measured / G_c
  long steps = 0;
  long crossing_pairs = 0;  // bonds across the ligament
  long broken_other = 0;    // broken bonds that do not cross the plane (must be 0)
  bool separated = false;
};

constexpr double kGc = 100.0;  // J/m^2
constexpr double kDx = 1e-3;
// Lower notch depth in cells (> 3 + 0.87, the reach of a family); the upper
// notch fills the width (a whole number of cells) above the ligament.
constexpr double kNotch = 4.1;
// The bar holds the plane's crossing bonds (ends up to 3 cells from it) and the
// full families of their ends (3.87 cells further): 6 cells on each side.
constexpr int kHalfLength = 6;
// Pull speed / (s_c c_P): the opening grows by 1.5-2.5 % of s_c dx per step.
constexpr double kSpeed = 0.025;

template <int D>
SeparationResult separate(const FractureCase& c, int ligament, double speed_factor) {
  const int width = static_cast<int>(std::ceil(2 * kNotch + ligament));
  const double nu = c.model == SolidModel::lps ? 1.0 / 3.0 : 0.25;  // PMB: nu = 1/4 only
  CaseSpec spec = block_case(D, Eigen::Vector3i(2 * kHalfLength, width, width), kDx, c.model,
                             c.influence, nu);
  MaterialSpec& material = spec.materials.at("m");
  material.fracture.kind = FractureSpec::Kind::energy;
  material.fracture.value = kGc;
  material.fracture.calibration = FractureSpec::Calibration::none;  // the energy argument's s_c
  material.fracture.law = c.law;

  const double length = 2 * kHalfLength * kDx, lateral = width * kDx;
  const double x0 = kHalfLength * kDx, delta = spec.horizon();
  const double lo = kNotch * kDx, hi = (kNotch + ligament) * kDx;
  auto slab = [&](double x_lo, double x_hi) {
    return box_region(Vec3(x_lo, 0, 0), Vec3(x_hi, lateral, D == 3 ? lateral : 0.0));
  };
  BoundarySpec held, pulled, keep_left, keep_right;
  held.name = "held";
  held.region = slab(0, x0);
  pulled.name = "pulled";
  pulled.region = slab(x0, length);
  for (int d = 0; d < D; ++d) {
    held.fixed[d] = true;
    pulled.velocity[d] = 0.0;
  }
  keep_left.name = "keep_left";
  keep_left.region = slab(0, x0 - delta);
  keep_left.no_fail = true;
  keep_right.name = "keep_right";
  keep_right.region = slab(x0 + delta, length);
  keep_right.no_fail = true;

  // Notches: precracks in the plane outside the ligament [lo, hi] (per lateral
  // axis), reaching a cell past the faces so that they cut every bond there.
  const double pad = kDx;
  if constexpr (D == 2) {
    PrecrackSpec below, above;
    below.a = Vec3(x0, -pad, 0);
    below.b = Vec3(x0, lo, 0);
    above.a = Vec3(x0, hi, 0);
    above.b = Vec3(x0, lateral + pad, 0);
    spec.precracks = {below, above};
  } else {
    const double full = lateral + 2 * pad;
    auto rectangle = [&](const Vec3& corner, const Vec3& e1, const Vec3& e2) {
      PrecrackSpec p;
      p.a = corner;
      p.edge1 = e1;
      p.edge2 = e2;
      return p;
    };
    spec.precracks = {
        rectangle(Vec3(x0, -pad, -pad), Vec3(0, full, 0), Vec3(0, 0, lo + pad)),
        rectangle(Vec3(x0, -pad, hi), Vec3(0, full, 0), Vec3(0, 0, lateral + pad - hi)),
        rectangle(Vec3(x0, -pad, -pad), Vec3(0, lo + pad, 0), Vec3(0, 0, full)),
        rectangle(Vec3(x0, hi, -pad), Vec3(0, lateral + pad - hi, 0), Vec3(0, 0, full)),
    };
  }

  // Pull speed as a fraction of s_c c_P: the opening grows by speed_factor s_c
  // c_P dt (0.6-1 speed_factor s_c dx, depending on the stable step) per step.
  const MaterialLaw law = make_material_law(material, D, delta, spec.thickness, spec.horizon_factor,
                                            spec.lattice_angle_deg);
  const double c_p = std::sqrt((law.bulk_modulus + 4.0 / 3.0 * law.shear_modulus) / law.density);
  const double speed = speed_factor * law.critical_stretch * c_p;
  pulled.velocity[0] = speed;
  spec.boundaries = {held, pulled, keep_left, keep_right};

  Simulation<D> sim(spec);
  auto& p = sim.points();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.reference[i][0] > x0) p.velocity[i][0] = speed;
  sim.initialise();
  const double k0 = sim.energies().kinetic;

  // Bond halves that cross the plane (all in the ligament: the precracks cut the rest).
  const BondFamilies& bonds = sim.bonds();
  std::vector<std::int64_t> crossing;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::int64_t k = bonds.offset[i]; k < bonds.offset[i + 1]; ++k)
      if ((p.reference[i][0] - x0) * (p.reference[bonds.partner[k]][0] - x0) < 0)
        crossing.push_back(k);
  auto intact_crossing = [&] {
    long n = 0;
    for (std::int64_t k : crossing) n += bonds.intact[k];
    return n;
  };

  SeparationResult result;
  result.crossing_pairs = static_cast<long>(crossing.size() / 2);
  // The last bonds to go are nearly parallel to the plane (stretch = opening
  // x / r^2 with x >= 1 cell, r <= 3.87 cells): the halves are apart by an
  // opening of 15 s_c dx; allow twice that.
  const long max_steps = static_cast<long>(30 * law.critical_stretch * kDx / (speed * sim.dt()));
  while (sim.step_index() < max_steps) {
    sim.step();
    if (sim.step_index() % 10 == 0 && intact_crossing() == 0) {
      result.separated = true;
      break;
    }
  }
  result.steps = sim.step_index();
  const EnergyReport e = sim.energies();
  const double area = D == 3 ? (hi - lo) * (hi - lo) : (hi - lo) * spec.thickness;
  result.g_ratio = (e.external_work - (e.kinetic - k0) - e.strain) / area / kGc;
  long broken_all = 0;
  for (std::uint8_t intact : bonds.intact) broken_all += 1 - intact;
  result.broken_other = (broken_all - 2 * result.crossing_pairs) / 2;
  return result;
}

SeparationResult separate_case(const FractureCase& c, double speed_factor) {
  // Ligament: 16 cells in 2D, 8 x 8 cells in 3D.
  return c.dimension == 2 ? separate<2>(c, 16, speed_factor) : separate<3>(c, 8, speed_factor);
}

std::string case_label(const FractureCase& c) {
  return fmt::format("{}D {} {}{}", c.dimension, c.model == SolidModel::lps ? "lps" : "pmb",
                     influence_name(c.influence), c.law == FractureSpec::Law::bilinear ? " bilinear" : "");
}

void PrintTo(const FractureCase& c, std::ostream* os) { *os << case_label(c); }

class FractureEnergy : public ::testing::TestWithParam<FractureCase> {};

TEST_P(FractureEnergy, DissipatesGcPerUnitArea) {
  const FractureCase c = GetParam();
  const auto start = std::chrono::steady_clock::now();
  const SeparationResult r = separate_case(c, kSpeed);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("  %-22s G_measured/G_c = %.4f  (%ld steps, %ld crossing bonds, %.1f s)\n",
              case_label(c).c_str(), r.g_ratio, r.steps, r.crossing_pairs, seconds);
  ASSERT_TRUE(r.separated) << "the halves must come apart";
  EXPECT_EQ(r.broken_other, 0) << "only bonds across the plane may break";
  EXPECT_LE(std::abs(r.g_ratio - 1.0), 0.10);
}

std::vector<FractureCase> all_cases() {
  std::vector<FractureCase> cases;
  for (int d : {2, 3})
    for (SolidModel m : {SolidModel::lps, SolidModel::pmb})
      for (InfluenceKind k :
           {InfluenceKind::gaussian, InfluenceKind::constant, InfluenceKind::inverse_distance})
        cases.push_back({d, m, k});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(All, FractureEnergy, ::testing::ValuesIn(all_cases()),
                         [](const auto& param_info) {
                           const FractureCase& c = param_info.param;
                           return fmt::format("d{}_{}_{}", c.dimension,
                                              c.model == SolidModel::lps ? "lps" : "pmb",
                                              influence_name(c.influence));
                         });

// The bilinear softening law (fracture_law: bilinear) keeps the brittle bond's work, so the
// plane dissipates the same G_c: its bonds soften from s_0 = s_c / sqrt(8) and break at
// s_c sqrt(8), and the energy balance counts what the softened bonds still store.
INSTANTIATE_TEST_SUITE_P(Bilinear, FractureEnergy,
                         ::testing::Values(FractureCase{2, SolidModel::lps, InfluenceKind::gaussian,
                                                        FractureSpec::Law::bilinear},
                                           FractureCase{2, SolidModel::pmb, InfluenceKind::constant,
                                                        FractureSpec::Law::bilinear},
                                           FractureCase{3, SolidModel::lps, InfluenceKind::constant,
                                                        FractureSpec::Law::bilinear}),
                         [](const auto& param_info) {
                           const FractureCase& c = param_info.param;
                           return fmt::format("d{}_{}_{}", c.dimension,
                                              c.model == SolidModel::lps ? "lps" : "pmb",
                                              influence_name(c.influence));
                         });

// The pull is slow enough: at half the speed (half the stretch overshoot per
// step) the measured energy changes by less than a per cent (2D; 3D alike).
TEST(FractureEnergySpeed, ConvergedInPullSpeed) {
  for (const FractureCase& c : all_cases()) {
    if (c.dimension != 2) continue;
    const double full = separate_case(c, kSpeed).g_ratio;
    const double half = separate_case(c, 0.5 * kSpeed).g_ratio;
    std::printf("  %-22s G/G_c at the test speed: %.4f, at half of it: %.4f\n",
                case_label(c).c_str(), full, half);
    EXPECT_NEAR(full / half, 1.0, 0.01);
  }
}

}  // namespace
}  // namespace perifrac::testing
