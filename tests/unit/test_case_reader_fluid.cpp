// The case reader: fluids, coupling and fluid probes.
#include <gtest/gtest.h>

#include <tuple>

#include "case_reader_support.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

using namespace case_test;

const char* kFluidCase = R"(dimension: 2
discretization: {spacing: 0.01}
materials: {m: {density: 1000, youngs_modulus: 1e6, poisson_ratio: 0.25}}
bodies:
  - {name: tank, material: m, rigid: true, region: {box: {min: [-0.03, -0.03], max: [0.13, 0]}}}
fluids:
  - name: water
    region: {box: {min: [0, 0], max: [0.1, 0.1]}}
    rho0: 998
    sound_speed: 20
    tait_exponent: 4
    background_pressure: 100
    viscosity: 1e-3
    hydrostatic_initial: true
    C_PST: 0.01
    v_max: 2.5
    C_l: 0.5
    C_q: 0.25
    C_RF: 0.02
    density_reinit_every: 2
  - region: {box: {min: [0, 0.2], max: [0.1, 0.3]}}
    rho0: 998
    sound_speed: 20
coupling: {wall_model: paper, slip: free_slip}
gravity: [0, -9.8]
time: {steps: 1}
)";

TEST(CaseReader, FluidsAndCoupling) {
  const CaseSpec s = read(kFluidCase);
  ASSERT_EQ(s.fluids.size(), 2u);
  const FluidSpec& f = s.fluids[0];
  EXPECT_EQ(f.name, "water");
  EXPECT_EQ(std::tuple(f.rho0, f.sound_speed, f.tait_exponent, f.background_pressure, f.viscosity),
            std::tuple(998.0, 20.0, 4.0, 100.0, 1e-3));
  EXPECT_TRUE(f.hydrostatic_initial);
  EXPECT_EQ(std::tuple(f.shifting, f.v_max, f.linear_viscosity, f.quadratic_viscosity, f.repulsion,
                       f.density_reinit_every),
            std::tuple(0.01, 2.5, 0.5, 0.25, 0.02, 2L));
  EXPECT_EQ(f.source.line, 7);
  const FluidSpec& d = s.fluids[1];  // defaults
  EXPECT_EQ(d.name, "fluid1");
  EXPECT_EQ(std::tuple(d.tait_exponent, d.background_pressure, d.viscosity, d.hydrostatic_initial),
            std::tuple(7.0, 0.0, 0.0, false));
  EXPECT_EQ(std::tuple(d.shifting, d.v_max, d.linear_viscosity, d.quadratic_viscosity, d.repulsion,
                       d.density_reinit_every),
            std::tuple(0.0, 0.0, 0.0, 0.0, 0.01, 0L));
  EXPECT_EQ(s.coupling.wall_model, CouplingSpec::WallModel::paper);
  EXPECT_TRUE(s.coupling.free_slip);
  const CaseSpec m = read(kMinimal);
  EXPECT_TRUE(m.fluids.empty());
  EXPECT_EQ(m.coupling.wall_model, CouplingSpec::WallModel::adami);
  EXPECT_FALSE(m.coupling.free_slip);
}

TEST(CaseReader, FluidsRoundTrip) {
  const CaseSpec first = read(kFluidCase);
  const std::string resolved = resolved_case_yaml(first);
  SCOPED_TRACE(resolved);
  const CaseSpec second = read(resolved);
  ASSERT_EQ(second.fluids.size(), first.fluids.size());
  for (std::size_t k = 0; k < first.fluids.size(); ++k) {
    const FluidSpec &a = first.fluids[k], &b = second.fluids[k];
    EXPECT_EQ(std::tuple(a.name, a.rho0, a.sound_speed, a.tait_exponent, a.background_pressure,
                         a.viscosity, a.hydrostatic_initial, a.shifting, a.v_max),
              std::tuple(b.name, b.rho0, b.sound_speed, b.tait_exponent, b.background_pressure,
                         b.viscosity, b.hydrostatic_initial, b.shifting, b.v_max));
    EXPECT_EQ(std::tuple(a.linear_viscosity, a.quadratic_viscosity, a.repulsion, a.density_reinit_every),
              std::tuple(b.linear_viscosity, b.quadratic_viscosity, b.repulsion, b.density_reinit_every));
  }
  EXPECT_EQ(second.coupling.wall_model, first.coupling.wall_model);
  EXPECT_EQ(second.coupling.free_slip, first.coupling.free_slip);
  EXPECT_EQ(resolved_case_yaml(second), resolved);
}

TEST(CaseErrors, FluidValues) {
  const std::string base = kFluidCase;
  EXPECT_EQ(read_error(base, {"fluids.0.rho0=-1"}).key(), "fluids.0.rho0");
  EXPECT_EQ(read_error(base, {"fluids.0.density_reinit_every=-2"}).key(), "fluids.0.density_reinit_every");
  EXPECT_EQ(read_error(base, {"fluids.0.v_max=0"}).key(), "fluids.0.C_PST");
  EXPECT_EQ(read_error(base, {"coupling.slip=slippy"}).key(), "coupling.slip");
  EXPECT_EQ(read_error(base, {"fluids.1.name=water"}).key(), "fluids.1.name");
}

TEST(CaseReader, FluidProbes) {
  const CaseSpec s = read(std::string(kFluidCase) +
                          "probes:\n"
                          "  - {name: front, field: fluid_front, axis: y}\n"
                          "  - {name: edge, field: fluid_front, axis: x, min_neighbours: 5}\n"
                          "  - {name: bottom, field: pressure, point: [0.05, 0.01]}\n");
  ASSERT_EQ(s.probes.size(), 3u);
  EXPECT_EQ(std::tuple(s.probes[0].field, s.probes[0].axis, s.probes[0].min_neighbours),
            std::tuple(std::string("fluid_front"), 1, 3L));
  EXPECT_EQ(std::tuple(s.probes[1].axis, s.probes[1].min_neighbours), std::tuple(0, 5L));
  EXPECT_EQ(s.probes[2].field, "pressure");
  EXPECT_EQ(s.probes[2].point, Vec3(0.05, 0.01, 0));
  const std::string resolved = resolved_case_yaml(s);
  SCOPED_TRACE(resolved);
  const CaseSpec back = read(resolved);
  ASSERT_EQ(back.probes.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_EQ(std::tuple(back.probes[k].name, back.probes[k].field, back.probes[k].axis,
                         back.probes[k].min_neighbours, back.probes[k].point),
              std::tuple(s.probes[k].name, s.probes[k].field, s.probes[k].axis,
                         s.probes[k].min_neighbours, s.probes[k].point));
  EXPECT_EQ(resolved_case_yaml(back), resolved);
}

TEST(CaseErrors, FluidProbeValues) {
  const std::string base = std::string(kFluidCase) + "probes:\n  - {name: f, field: fluid_front, axis: x}\n";
  EXPECT_EQ(read_error(base, {"probes.0.axis=z"}).key(), "probes.0.axis");
  EXPECT_EQ(read_error(base, {"probes.0.min_neighbours=-1"}).key(), "probes.0.min_neighbours");
  EXPECT_EQ(read_error(base, {"probes.0.point=[0, 0]"}).key(), "probes.0.point");
  const std::string pressure = std::string(kFluidCase) +
                               "probes:\n  - {name: p, field: pressure, point: [0, 0]}\n";
  EXPECT_EQ(read_error(pressure, {"probes.0.axis=x"}).key(), "probes.0.axis");
  // A fluid probe needs a fluid.
  EXPECT_EQ(read_error(std::string(kMinimal) + "probes:\n  - {field: pressure, point: [0, 0]}\n").key(),
            "probes.0.field");
}

TEST(CaseReader, SurfaceDensityFloor) {
  EXPECT_FALSE(read(kFluidCase).fluids[0].surface_density_floor);
  const CaseSpec s = read(kFluidCase, {"fluids.0.surface_density_floor=true"});
  EXPECT_TRUE(s.fluids[0].surface_density_floor);
  EXPECT_TRUE(read(resolved_case_yaml(s)).fluids[0].surface_density_floor);
}

}  // namespace
}  // namespace perifrac
