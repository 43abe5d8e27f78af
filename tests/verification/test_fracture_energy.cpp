// Fracture-energy verification: separating a specimen across a plane must
// dissipate G_c per unit area (within 10 %), with the critical stretch the code
// derives from G_c, for every model, dimension and influence function at
// delta = 3 dx.
//
// The specimen is a bar along x, cut by the plane x = X0 (which lies between two
// lattice columns). One end is held, the other pulled at a slow constant speed
// until no intact bond crosses the plane. The energy dissipated by the broken
// bonds is what the supports put in minus what is left:
//     D = K_0 + W_ext - K_end - U_end
// (K_0: the kinetic energy of the initial velocity profile, U_0 = 0), a balance
// that velocity Verlet keeps to far below a per cent (test_dynamics.cpp), so the
// measurement does not depend on how the bonds break, only on the energy.
//
// What makes the measurement fair:
//  * Only the bonds crossing the plane may break: every point farther than delta
//    from the plane is no_fail. The points within delta still have bonds that do
//    not cross the plane; the double-edge notch (below) makes the crossing bonds
//    the most stretched ones, and the test counts the non-crossing bonds that
//    break anyway and reports them.
//  * The notches are precracks in the plane, deeper than the reach of a family
//    (delta plus half a cell diagonal), so every bond that crosses the ligament
//    has both ends in the body: the ligament holds exactly the bulk density of
//    crossing bonds, with no free-surface deficit, and the crack area is the
//    ligament area. The notch tips sit 0.1 dx off any crossing point of a lattice
//    bond, so no bond is cut by a tip tie and the ligament, a whole number of
//    cells long, holds a whole number of lattice periods.
//  * The pull starts with the linear velocity profile of a homogeneous strain
//    rate (no step wave), and is slow: c_P t_fail / L is a few tens of transits.
//    The ratio is reported together with the same run at half the speed.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

#include "case_builder.hpp"
#include "perifrac/app/simulation.hpp"

namespace perifrac::testing {
namespace {

struct FractureCase {
  int dimension;
  SolidModel model;
  InfluenceKind influence;
};

struct SeparationResult {
  double g_ratio = 0;          // G_measured / G_c
  long steps = 0;
  long crossing_pairs = 0;     // bonds across the ligament
  long broken_other = 0;       // broken bonds that do not cross the plane
  bool separated = false;
};

const char* influence_name(InfluenceKind kind) {
  return kind == InfluenceKind::gaussian   ? "gaussian"
         : kind == InfluenceKind::constant ? "constant"
                                           : "inverse_distance";
}

// Sizes in cells. The notch depth must exceed the family reach (3 + 0.87 cells
// in 3D); the notch tips are at 4.1 cells from the lower faces and 4.1 cells
// below the upper faces' ligament end, ligament `lig` cells long.
struct SpecimenSize {
  int length;    // along x; the plane is at length / 2
  int ligament;  // cells across the ligament (each lateral direction)
};

constexpr double kNotch = 4.1;  // cells, lower notch depth (upper: width - 4.1 - ligament)
constexpr double kGc = 100.0;   // J/m^2

template <int D>
SeparationResult separate(const FractureCase& c, const SpecimenSize& size, double speed_factor) {
  const double dx = 1e-3;
  const int width = static_cast<int>(std::ceil(2 * kNotch + size.ligament));
  CaseSpec spec = block_case(D, Eigen::Vector3i(size.length, width, width), dx, c.model,
                             c.influence, 0.25);
  MaterialSpec& material = spec.materials.at("m");
  material.fracture.kind = FractureSpec::Kind::energy;
  material.fracture.value = kGc;

  const double length = size.length * dx, lateral = width * dx;
  const double x0 = 0.5 * length, delta = spec.horizon();
  const double lo = kNotch * dx, hi = (kNotch + size.ligament) * dx;
  const double zmax = D == 3 ? lateral : 0.0;

  auto box = [&](double x_lo, double x_hi) {
    return box_region(Vec3(x_lo, 0, 0), Vec3(x_hi, lateral, zmax));
  };
  BoundarySpec held, pulled, keep_left, keep_right;
  held.name = "held";
  held.region = box(0, 2 * dx);
  pulled.name = "pulled";
  pulled.region = box(length - 2 * dx, length);
  for (int d = 0; d < D; ++d) {
    held.fixed[d] = true;
    pulled.velocity[d] = 0.0;
  }
  keep_left.name = "keep_left";
  keep_left.region = box(0, x0 - delta);
  keep_left.no_fail = true;
  keep_right.name = "keep_right";
  keep_right.region = box(x0 + delta, length);
  keep_right.no_fail = true;

  // Notches: precracks in the plane outside the ligament [lo, hi] (per lateral axis).
  const double pad = dx;  // reach past the faces so that the edges cut every bond
  if constexpr (D == 2) {
    PrecrackSpec below, above;
    below.a = Vec3(x0, -pad, 0);
    below.b = Vec3(x0, lo, 0);
    above.a = Vec3(x0, hi, 0);
    above.b = Vec3(x0, lateral + pad, 0);
    spec.precracks = {below, above};
  } else {
    const double full = lateral + 2 * pad;
    auto strip = [&](const Vec3& corner, const Vec3& e1, const Vec3& e2) {
      PrecrackSpec p;
      p.a = corner;
      p.edge1 = e1;
      p.edge2 = e2;
      return p;
    };
    spec.precracks = {
        strip(Vec3(x0, -pad, -pad), Vec3(0, full, 0), Vec3(0, 0, lo + pad)),
        strip(Vec3(x0, -pad, hi), Vec3(0, full, 0), Vec3(0, 0, lateral + pad - hi)),
        strip(Vec3(x0, -pad, -pad), Vec3(0, lo + pad, 0), Vec3(0, 0, full)),
        strip(Vec3(x0, hi, -pad), Vec3(0, lateral + pad - hi, 0), Vec3(0, 0, full)),
    };
  }

  // The pull speed is a fraction of s_c c_P: the bar reaches s_c after
  // (1 / speed_factor) * (L / length) wave transits.
  MaterialLaw probe = make_material_law(material, D, delta, spec.thickness);
  const double c_p = std::sqrt((probe.bulk_modulus + 4.0 / 3.0 * probe.shear_modulus) / probe.density);
  const double speed = speed_factor * probe.critical_stretch * c_p;
  pulled.velocity[0] = speed;
  spec.boundaries = {held, pulled, keep_left, keep_right};
  spec.time.steps = 1;  // the loop below decides

  Simulation<D> sim(spec);
  auto& p = sim.points();
  const double x_held = 1.5 * dx, x_pulled = length - 1.5 * dx;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = std::clamp(p.reference[i][0], x_held, x_pulled);
    p.velocity[i] = Vec<D>::Zero();
    p.velocity[i][0] = speed * (x - x_held) / (x_pulled - x_held);
  }
  sim.initialise();
  const double k0 = sim.energies().kinetic;

  // Bond halves that cross the plane (they are all in the ligament: the
  // precracks removed the others).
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
  // Guard: ten times the time the bar needs to reach s_c everywhere.
  const long max_steps = static_cast<long>(10 * probe.critical_stretch * length / speed / sim.dt());
  while (sim.step_index() < max_steps) {
    sim.step();
    if (sim.step_index() % 10 == 0 && intact_crossing() == 0) {
      result.separated = true;
      break;
    }
  }
  result.steps = sim.step_index();
  const EnergyReport e = sim.energies();
  const double area = D == 3 ? std::pow(hi - lo, 2) : (hi - lo) * spec.thickness;
  result.g_ratio = (k0 + e.external_work - e.kinetic - e.strain) / area / kGc;
  long broken_crossing = 0;
  for (std::int64_t k : crossing) broken_crossing += 1 - bonds.intact[k];
  long broken_all = 0;
  for (std::uint8_t intact : bonds.intact) broken_all += 1 - intact;
  result.broken_other = (broken_all - broken_crossing) / 2;
  return result;
}

SeparationResult separate_case(const FractureCase& c, double speed_factor) {
  // 2D: a 24 x 24.2-cell strip with a 16-cell ligament; 3D: 16 x 16.2^2 with 8^2.
  return c.dimension == 2 ? separate<2>(c, {24, 16}, speed_factor)
                          : separate<3>(c, {16, 8}, speed_factor);
}

class FractureEnergy : public ::testing::TestWithParam<FractureCase> {};

TEST_P(FractureEnergy, DissipatesGcPerUnitArea) {
  const FractureCase c = GetParam();
  const double speed = std::getenv("FE_SPEED") ? std::atof(std::getenv("FE_SPEED")) : 0.05;
  const SeparationResult r = separate_case(c, speed);
  std::printf("  %dD %s %-16s G_measured/G_c = %.4f  (%ld steps, %ld crossing bonds, %ld other broken%s)\n",
              c.dimension, c.model == SolidModel::lps ? "lps" : "pmb", influence_name(c.influence),
              r.g_ratio, r.steps, r.crossing_pairs, r.broken_other, r.separated ? "" : ", NOT SEPARATED");
  ASSERT_TRUE(r.separated) << "the halves must come apart";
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
                         [](const auto& info) {
                           const FractureCase& c = info.param;
                           return fmt::format("d{}_{}_{}", c.dimension,
                                              c.model == SolidModel::lps ? "lps" : "pmb",
                                              influence_name(c.influence));
                         });

}  // namespace
}  // namespace perifrac::testing
