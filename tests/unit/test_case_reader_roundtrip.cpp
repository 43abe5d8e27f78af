// The resolved case round trip, every section: read -> resolved_case_yaml -> read gives
// the same CaseSpec, value for value. Every key bound in the parameter table is compared
// through the table (so a new key is covered the day it is added); what the table does
// not bind (names, regions, geometry, one-of choices) is compared by hand below.
#include <gtest/gtest.h>

#include "perifrac/io/case_reader.hpp"
#include "perifrac/io/case_regions.hpp"
#include "perifrac/io/parameter_fields.hpp"

namespace perifrac {
namespace {

using namespace case_detail;

// 2D, dynamic: every list section with non-default values, fluids with an inflow,
// coupling and contact away from their defaults.
const char* kEverything2D = R"(dimension: 2
thickness: 0.02
discretization: {spacing: 0.01, horizon: 3.5, lattice_angle: 30, lattice_origin: [0.001, 0.002],
                 partial_volumes: false}
materials:
  rock: {density: 2500, youngs_modulus: 10e9, poisson_ratio: 0.2, influence_alpha: 0.3,
         critical_stretch: 0.002, fracture_law: bilinear, softening_ratio: 5}
  soft: {model: correspondence, density: 1000, bulk_modulus: 1e6, shear_modulus: 5e5,
         stabilization: 0.3, influence: constant, fracture_energy: 10, fracture_calibration: none}
  steel: {model: pmb, density: 7850, shear_modulus: 80e9, influence: inverse_distance}
regions:
  lid: {box: {min: [0, 0.9], max: [1, 1]}}
bodies:
  - {name: plate, material: rock, region: {box: {min: [0, 0], max: [1, 1]}}, spacing: 0.05,
     horizon: 4, lattice_angle: 10, lattice_origin: [0.01, 0.02], jitter: {amplitude: 0.2, seed: 42}}
  - {material: soft, region: {annulus: {center: [2, 0], inner_radius: 0.1, outer_radius: 0.2}},
     initial_velocity: [1, -1], initial_displacement_gradient: [[1e-3, 0], [2e-3, -1e-3]],
     initial_displacement_origin: [2, 0.5]}
  - {name: wall, material: steel, region: {polygon: [[3, 0], [4, 0], [3, 1]]}, rigid: true}
precracks:
  - segment: [[0, 0.5], [0.3, 0.5]]
boundary_conditions:
  - {region: lid, fixed: [x], velocity: {y: -0.5}, body_force: [0, 1e5], ramp_steps: 10,
     no_fail: true, body: plate}
  - {name: load, pressure: {value: 2e6, face: [[0, 0], [1, 0]], normal: [0, 3]}, ramp_steps: 5}
symmetry_planes:
  - {axis: y, position: 0}
  - {axis: x, position: -0.5, region: {difference: {base: {everywhere: {}},
                                                     minus: [lid, {box: {min: [0, 0], max: [1, 1]}}]}}}
gravity: [0, -9.81]
damping: 2.5
probes:
  - {name: tip, point: [0.5, 1], field: velocity}
  - {field: pressure, point: [0.1, 0.1]}
  - {name: front, field: fluid_front, axis: -y, min_neighbours: 7}
  - {name: crack, field: damage_front, point: [0, 0.5], direction: [2, 0], threshold: 0.25}
apertures:
  - {face: [[0, 0.5], [0.3, 0.5]], normal: [0, 1], symmetric: false, samples: 4}
  - {name: mouth, face: [[0, 0], [0, 1]], normal: [1, 0]}
fluids:
  - name: water
    region: {box: {min: [0, 0], max: [0.5, 0.5]}}
    spacing: 0.04
    lattice_angle: 5
    lattice_origin: [0.01, 0]
    rho0: 998
    sound_speed: 30
    tait_exponent: 4
    background_pressure: 100
    viscosity: 1e-3
    hydrostatic_initial: true
    C_PST: 0.1
    v_max: 2
    C_l: 0.5
    C_q: 0.25
    C_RF: 0.05
    density_reinit_every: 20
    surface_density_floor: true
    density_diffusion: 0.1
    inflow: {region: {union: [{box: {min: [0, 0], max: [0.1, 0.5]}}]}, velocity: [0.5, 0], rate: 0.01}
  - {region: {box: {min: [1, 1], max: [2, 2]}}, rho0: 1000, sound_speed: 10, spacing: 0.04,
     lattice_angle: 5, lattice_origin: [0.01, 0],
     inflow: {region: {box: {min: [1, 1.8], max: [2, 2]}}, velocity: [0, -1], pressure: 2e5, ramp_time: 1e-3}}
coupling: {wall_model: paper, slip: free_slip, mirror_walls: false, wall_sampling: solid_points,
           crack_flow: lubrication, crack_feed: points, crack_inlet: [0.5, 0.5]}
contact: {distance: 0.8, stiffness: 20, self_contact: true, skin: 0.25}
in_situ: {steps: 400, damping: 2e4, fracture_reference: undeformed, fluid: drained}
time: {steps: 1e4, dt: 1e-7, safety_factor: 0.6}
output: {frame_every: 100, series_every: 10, fields: [damage, velocity], checkpoint_every: 500,
        checkpoint_wall_seconds: 1800.5}
)";

// 3D: rectangle and disk precracks, 3D regions and vectors, default contact, end_time.
const char* kEverything3D = R"(dimension: 3
discretization: {spacing: 0.01, lattice_origin: [0, 0, 0.005]}
materials:
  glass: {density: 2440, youngs_modulus: 70e9, bulk_modulus: 40e9, fracture_toughness: 0.75e6}
bodies:
  - {name: block, material: glass, region: {box: {min: [0, 0, 0], max: [0.2, 0.1, 0.1]}},
     initial_velocity: [0, 0, -1]}
  - {name: pipe, material: glass, spacing: 0.004,
     region: {tube: {center: [1, 0, 0], inner_radius: 0.02, outer_radius: 0.03, axis: [0, 1, 0],
                     length_min: -0.1, length_max: 0.1}}}
  - {material: glass, region: {cylinder: {center: [2, 0, 0], radius: 0.05, length_min: 0,
                                          length_max: 0.1}}}
precracks:
  - rectangle: {corner: [0, 0.05, 0], edge1: [0.05, 0, 0], edge2: [0, 0, 0.1]}
  - disk: {center: [0.1, 0.05, 0.05], normal: [0, 2, 0], radius: 0.02}
boundary_conditions:
  - {region: {box: {min: [0, 0, 0], max: [0.01, 0.1, 0.1]}}, fixed: [x, y, z]}
  - {region: {everywhere: {}}, velocity: {z: -1, x: 0.5}, body: pipe}
  - {region: {tube: {center: [2, 0, 0], inner_radius: 0.04, outer_radius: 0.05, length_min: 0,
                     length_max: 0.1}}, body: body2, ramp_steps: 40,
     cylinder_stress: {xx: -2e6, yy: -1e6, center: [2, 0, 0], radius: 0.05, length: 0.1}}
symmetry_planes: [{axis: z, position: 0}]
probes: [{point: [0.1, 0.1, 0.1], field: displacement}]
contact: {}
fluids: [{name: crack_water, rho0: 1000, sound_speed: 1500, viscosity: 1e-3}]
coupling: {crack_flow: lubrication, crack_inlet: [0.1, 0.05, 0.05], crack_injection_rate: 1e-5}
in_situ: {steps: 40}
time: {end_time: 1e-4}
)";

// 2D, static: the solver's own keys and a held fluid.
const char* kStatic2D = R"(dimension: 2
discretization: {spacing: 0.1}
materials: {m: {density: 1000, youngs_modulus: 1e9, poisson_ratio: 0.25}}
bodies: [{material: m, region: {box: {min: [0, 0], max: [4, 2]}}}]
boundary_conditions:
  - {region: {box: {min: [0, 0], max: [4, 0.1]}}, fixed: [y]}
  - {pressure: {value: -1e5, face: [[0, 2], [4, 2]], normal: [0, -1]}, body: body0}
fluids:
  - {region: {box: {min: [1, 1], max: [2, 1.2]}}, rho0: 1000, sound_speed: 50, hold_pressure: 1e6,
     viscosity: 1e-3}
coupling: {crack_flow: lubrication, crack_inlet: [0.5, 1], crack_inlet_pressure: 2e6}
time: {solver: static, tolerance: 1e-8, max_iterations: 5000, safety_factor: 0.9}
output: {frame_every: 0, series_every: 25}
)";

std::string region_text(const RegionPtr& r, int dim) { return r ? region_yaml(*r, dim) : "none"; }

// Every key of `section` that the table binds, compared in the resolved case's exact text
// (the shortest form that reads back to the same double: equal text, equal bits).
template <class S>
void expect_same_fields(const Section<S>& section, const S& a, const S& b, int dim) {
  for (const Field<S>& f : section.fields) {
    if (std::holds_alternative<std::monostate>(f.access)) continue;
    EXPECT_EQ(field_value(f, a, dim), field_value(f, b, dim)) << section.entry << "." << f.key;
  }
}

template <class S, class Compare>
void expect_same_list(const std::vector<S>& a, const std::vector<S>& b, Compare compare) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("entry " + std::to_string(i));
    compare(a[i], b[i]);
  }
}

void expect_same_spec(const CaseSpec& a, const CaseSpec& b) {
  const int dim = a.dimension;
  EXPECT_EQ(a.dimension, b.dimension);
  expect_same_fields(top_params(), a, b, dim);
  expect_same_fields(discretization_params(), a, b, dim);
  expect_same_fields(load_params(), a, b, dim);
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (const auto& [name, m] : a.materials) {
    SCOPED_TRACE("material " + name);
    const MaterialSpec& n = b.materials.at(name);
    expect_same_fields(material_params(), m, n, dim);
    EXPECT_EQ(std::tuple(m.youngs_modulus, m.poisson_ratio, m.bulk_modulus, m.shear_modulus),
              std::tuple(n.youngs_modulus, n.poisson_ratio, n.bulk_modulus, n.shear_modulus));
    EXPECT_EQ(std::tuple(m.fracture.kind, m.fracture.value),
              std::tuple(n.fracture.kind, n.fracture.value));
  }
  expect_same_list(a.bodies, b.bodies, [&](const BodySpec& x, const BodySpec& y) {
    expect_same_fields(body_params(), x, y, dim);
    EXPECT_EQ(std::tuple(x.name, x.material, x.initial_displacement_gradient),
              std::tuple(y.name, y.material, y.initial_displacement_gradient));
    EXPECT_EQ(region_text(x.region, dim), region_text(y.region, dim));
  });
  expect_same_list(a.precracks, b.precracks, [&](const PrecrackSpec& x, const PrecrackSpec& y) {
    expect_same_fields(precrack_params(), x, y, dim);
    EXPECT_EQ(std::tuple(x.a, x.b, x.edge1, x.edge2), std::tuple(y.a, y.b, y.edge1, y.edge2));
  });
  expect_same_list(a.boundaries, b.boundaries, [&](const BoundarySpec& x, const BoundarySpec& y) {
    expect_same_fields(boundary_params(), x, y, dim);
    EXPECT_EQ(std::tuple(x.name, x.body, x.pressure, x.face_a, x.face_b, x.face_normal),
              std::tuple(y.name, y.body, y.pressure, y.face_a, y.face_b, y.face_normal));
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(std::tuple(x.fixed[i], x.velocity[i]), std::tuple(y.fixed[i], y.velocity[i]));
    EXPECT_EQ(region_text(x.region, dim), region_text(y.region, dim));
  });
  expect_same_list(a.symmetry_planes, b.symmetry_planes,
                   [&](const SymmetryPlaneSpec& x, const SymmetryPlaneSpec& y) {
                     expect_same_fields(symmetry_params(), x, y, dim);
                     EXPECT_EQ(x.axis, y.axis);
                     EXPECT_EQ(region_text(x.region, dim), region_text(y.region, dim));
                   });
  expect_same_list(a.probes, b.probes, [&](const ProbeSpec& x, const ProbeSpec& y) {
    expect_same_fields(probe_params(), x, y, dim);
    EXPECT_EQ(std::tuple(x.name, x.field, x.point, x.axis, x.reversed, x.direction),
              std::tuple(y.name, y.field, y.point, y.axis, y.reversed, y.direction));
  });
  expect_same_list(a.apertures, b.apertures, [&](const ApertureSpec& x, const ApertureSpec& y) {
    expect_same_fields(aperture_params(), x, y, dim);
    EXPECT_EQ(std::tuple(x.name, x.a, x.b, x.normal), std::tuple(y.name, y.a, y.b, y.normal));
  });
  expect_same_list(a.fluids, b.fluids, [&](const FluidSpec& x, const FluidSpec& y) {
    expect_same_fields(fluid_params(), x, y, dim);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(region_text(x.region, dim), region_text(y.region, dim));
    ASSERT_EQ(x.inflow.has_value(), y.inflow.has_value());
    if (!x.inflow) return;
    expect_same_fields(inflow_params(), *x.inflow, *y.inflow, dim);
    EXPECT_EQ(region_text(x.inflow->region, dim), region_text(y.inflow->region, dim));
  });
  expect_same_fields(coupling_params(), a.coupling, b.coupling, dim);
  EXPECT_EQ(a.contact.enabled, b.contact.enabled);
  expect_same_fields(contact_params(), a.contact, b.contact, dim);
  expect_same_fields(in_situ_params(), a.in_situ, b.in_situ, dim);
  expect_same_fields(time_params(), a.time, b.time, dim);
  EXPECT_EQ(std::tuple(a.time.steps, a.time.end_time), std::tuple(b.time.steps, b.time.end_time));
  expect_same_fields(output_params(), a.output, b.output, dim);
  EXPECT_EQ(a.output.fields, b.output.fields);
}

class RoundTrip : public testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, EverySectionReadsBackTheSame) {
  const CaseSpec first = read_case_text(GetParam(), "case.yaml");
  const std::string resolved = resolved_case_yaml(first);
  SCOPED_TRACE(resolved);
  const CaseSpec second = read_case_text(resolved, "case.yaml");  // same name: same Source line
  expect_same_spec(first, second);
  EXPECT_EQ(resolved_case_yaml(second), resolved);  // a fixed point
}

INSTANTIATE_TEST_SUITE_P(CaseReader, RoundTrip,
                         testing::Values(kEverything2D, kEverything3D, kStatic2D),
                         [](const testing::TestParamInfo<const char*>& param) {
                           return std::string(param.index == 0   ? "Everything2D"
                                              : param.index == 1 ? "Everything3D"
                                                                 : "Static2D");
                         });

// The cases above exercise every section: each list is non-empty and each section that
// has a default differs from it somewhere, so a section the writer dropped would show.
TEST(RoundTrip, CasesCoverEverySection) {
  const CaseSpec a = read_case_text(kEverything2D, "a.yaml");
  const CaseSpec b = read_case_text(kEverything3D, "b.yaml");
  const CaseSpec s = read_case_text(kStatic2D, "s.yaml");
  EXPECT_TRUE(!a.precracks.empty() && !a.boundaries.empty() && !a.symmetry_planes.empty() &&
              !a.probes.empty() && !a.apertures.empty() && a.fluids.size() == 2 &&
              a.fluids[0].inflow && a.contact.enabled);
  EXPECT_EQ(b.precracks.size(), 2u);
  EXPECT_GT(b.precracks[1].radius, 0);  // a disk
  EXPECT_TRUE(b.contact.enabled);
  EXPECT_EQ(s.time.solver, SolverKind::static_relaxation);
  EXPECT_TRUE(s.fluids[0].hold_pressure.has_value());
  EXPECT_TRUE(s.boundaries[1].pressure.has_value());
}

// Every key the table binds is given a value other than its default in one of the cases,
// so that the round trip above compares something for it, and a key the reader forgot to
// read (it would keep its default) fails here. A new key needs a value in a case above.
template <class S>
void expect_set_somewhere(const Section<S>& section, const std::vector<const S*>& objects,
                          int dim) {
  for (const Field<S>& f : section.fields) {
    if (std::holds_alternative<std::monostate>(f.access)) continue;
    bool set = false;
    for (const S* obj : objects)
      set = set || field_value(f, *obj, dim) != field_value(f, default_of<S>(), dim);
    EXPECT_TRUE(set) << section.entry << "." << f.key << " keeps its default in every case";
  }
}

template <class S>
std::vector<const S*> all_of(const std::vector<CaseSpec>& cases,
                             const std::vector<S> CaseSpec::*list) {
  std::vector<const S*> out;
  for (const CaseSpec& c : cases)
    for (const S& s : c.*list) out.push_back(&s);
  return out;
}

TEST(RoundTrip, EveryBoundKeyIsSetInSomeCase) {
  const std::vector<CaseSpec> cases = {read_case_text(kEverything2D, "a.yaml"),
                                       read_case_text(kEverything3D, "b.yaml"),
                                       read_case_text(kStatic2D, "s.yaml")};
  std::vector<const CaseSpec*> specs;
  std::vector<const MaterialSpec*> materials;
  std::vector<const InflowSpec*> inflows;
  std::vector<const CouplingSpec*> couplings;
  std::vector<const ContactSpec*> contacts;
  std::vector<const TimeSpec*> times;
  std::vector<const OutputSpec*> outputs;
  std::vector<const InSituSpec*> in_situs;
  for (const CaseSpec& c : cases) {
    in_situs.push_back(&c.in_situ);
    specs.push_back(&c);
    for (const auto& entry : c.materials) materials.push_back(&entry.second);
    for (const FluidSpec& f : c.fluids)
      if (f.inflow) inflows.push_back(&*f.inflow);
    couplings.push_back(&c.coupling);
    contacts.push_back(&c.contact);
    times.push_back(&c.time);
    outputs.push_back(&c.output);
  }
  const int dim = 3;  // vectors in full: a 2D case's z is 0 either way
  expect_set_somewhere(top_params(), specs, dim);
  expect_set_somewhere(discretization_params(), specs, dim);
  expect_set_somewhere(load_params(), specs, dim);
  expect_set_somewhere(material_params(), materials, dim);
  expect_set_somewhere(body_params(), all_of(cases, &CaseSpec::bodies), dim);
  expect_set_somewhere(precrack_params(), all_of(cases, &CaseSpec::precracks), dim);
  expect_set_somewhere(boundary_params(), all_of(cases, &CaseSpec::boundaries), dim);
  expect_set_somewhere(symmetry_params(), all_of(cases, &CaseSpec::symmetry_planes), dim);
  expect_set_somewhere(probe_params(), all_of(cases, &CaseSpec::probes), dim);
  expect_set_somewhere(aperture_params(), all_of(cases, &CaseSpec::apertures), dim);
  expect_set_somewhere(fluid_params(), all_of(cases, &CaseSpec::fluids), dim);
  expect_set_somewhere(inflow_params(), inflows, dim);
  expect_set_somewhere(coupling_params(), couplings, dim);
  expect_set_somewhere(contact_params(), contacts, dim);
  expect_set_somewhere(in_situ_params(), in_situs, dim);
  expect_set_somewhere(time_params(), times, dim);
  expect_set_somewhere(output_params(), outputs, dim);
}

}  // namespace
}  // namespace perifrac
