// The case-file reader: valid cases, defaults, elastic constants, --set
// overrides, the resolved-case round trip, and every file in tests/bad_input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "perifrac/core/error.hpp"
#include "perifrac/io/case_elastic.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac {
namespace {

namespace fs = std::filesystem;

const char* kCase2D = R"(dimension: 2
thickness: 0.01
discretization:
  spacing: 0.001
  horizon: 3.015
  lattice_angle: 15
  lattice_origin: [0.0005, 0.0005]
  partial_volumes: false
materials:
  rock:
    density: 2500
    youngs_modulus: 10e9
    poisson_ratio: 0.2
    influence_alpha: 0.5
    fracture_energy: 22.9
    fracture_calibration: none
  steel:
    model: pmb
    density: 7850
    youngs_modulus: 200e9
    influence: constant
    critical_stretch: 0.001
regions:
  top: {box: {min: [0, 0.099], max: [0.1, 0.1]}}
  holed:
    difference:
      base: {box: {min: [0, 0], max: [0.1, 0.1]}}
      minus: [{cylinder: {center: [0.05, 0.05], radius: 0.01}}]
  alias: top
bodies:
  - name: plate
    material: rock
    region: holed
  - name: ring
    material: steel
    region: {annulus: {center: [0.2, 0.05], inner_radius: 0.01, outer_radius: 0.02}}
    rigid: true
    initial_velocity: [1, -2]
precracks:
  - segment: [[0.0, 0.05], [0.02, 0.05]]
boundary_conditions:
  - region: {box: {min: [0, 0], max: [0.1, 0.001]}}
    fixed: [x, y]
  - name: pull
    region: alias
    body: plate
    velocity: {y: 0.01}
    body_force: [1e6, 0]
    ramp_steps: 400
    no_fail: true
  - region: {union: [{polygon: [[0, 0], [1, 0], [0, 1]]}, {everywhere: {}}]}
    fixed: [x]
gravity: [0, -9.8]
damping: 5
probes:
  - name: tip
    point: [0.05, 0.1]
    field: displacement
  - point: [0.01, 0.01]
    field: damage
time:
  steps: 1e3
  dt: 1e-8
output:
  frame_every: 100
  fields: [damage, displacement]
)";

const char* kCase3D = R"(dimension: 3
discretization:
  spacing: 0.002
materials:
  glass:
    density: 2440
    bulk_modulus: 40e9
    shear_modulus: 30e9
    influence: inverse_distance
    fracture_toughness: 0.75e6
bodies:
  - name: block
    material: glass
    region:
      union:
        - {box: {min: [0, 0, 0], max: [0.1, 0.05, 0.02]}}
        - {cylinder: {center: [0.05, 0.05, 0], radius: 0.01, length_min: 0, length_max: 0.02}}
    initial_displacement_gradient: [[1e-6, 0, 0], [0, 0, 2e-6], [0, 2e-6, -0.5e-6]]
  - name: pipe
    material: glass
    region: {tube: {center: [0.3, 0, 0], inner_radius: 0.01, outer_radius: 0.015,
                    axis: [0, 3, 0], length_min: -0.05, length_max: 0.05}}
    rigid: yes
precracks:
  - rectangle: {corner: [0, 0.025, 0], edge1: [0.02, 0, 0], edge2: [0, 0, 0.02]}
  - disk: {center: [0.05, 0.025, 0.01], normal: [0, 2, 0], radius: 0.005}
boundary_conditions:
  - name: left
    region: {box: {min: [0, 0, 0], max: [0.002, 0.05, 0.02]}}
    fixed: [x, y, z]
  - region: everywhere_named
    velocity: {z: -1}
regions:
  everywhere_named: {everywhere: {}}
time:
  end_time: 1e-4
  safety_factor: 0.5
output:
  frame_every: 0
  series_every: 7
)";

const char* kMinimal = R"(dimension: 2
discretization: {spacing: 0.5}
materials: {m: {density: 1, youngs_modulus: 1, poisson_ratio: 0}}
bodies: [{material: m, region: {box: {min: [0, 0], max: [1, 1]}}}]
time: {steps: 1}
)";

CaseSpec read(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return read_case_text(text, "case.yaml", overrides);
}

InputError read_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    read(text, overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("", 0, 0, "", "");
}

// kMinimal with material `m` given by the two named elastic constants.
std::string material_case(const std::string& k1, double v1, const std::string& k2, double v2,
                          const std::string& model = "lps") {
  std::ostringstream text;
  text.precision(17);
  text << "dimension: 2\ndiscretization: {spacing: 0.5}\nmaterials:\n  m:\n    model: " << model
       << "\n    density: 1\n    " << k1 << ": " << v1 << "\n";
  if (!k2.empty()) text << "    " << k2 << ": " << v2 << "\n";
  text << "bodies: [{material: m, region: {box: {min: [0, 0], max: [1, 1]}}}]\ntime: {steps: 1}\n";
  return text.str();
}

template <class S>
const S& shape_of(const RegionPtr& r) {
  return std::get<S>(r->shape);
}

TEST(CaseReader, Full2D) {
  const CaseSpec s = read(kCase2D);
  EXPECT_EQ(s.file, "case.yaml");
  EXPECT_EQ(s.dimension, 2);
  EXPECT_DOUBLE_EQ(s.thickness, 0.01);
  EXPECT_DOUBLE_EQ(s.spacing, 0.001);
  EXPECT_DOUBLE_EQ(s.horizon_factor, 3.015);
  EXPECT_DOUBLE_EQ(s.horizon(), 0.003015);
  EXPECT_DOUBLE_EQ(s.lattice_angle_deg, 15);
  EXPECT_EQ(s.lattice_origin, Vec3(0.0005, 0.0005, 0));
  EXPECT_FALSE(s.partial_volumes);

  ASSERT_EQ(s.materials.size(), 2u);
  const MaterialSpec& rock = s.materials.at("rock");
  EXPECT_EQ(rock.name, "rock");
  EXPECT_EQ(rock.model, SolidModel::lps);
  EXPECT_DOUBLE_EQ(rock.density, 2500);
  EXPECT_DOUBLE_EQ(rock.youngs_modulus, 10e9);
  EXPECT_DOUBLE_EQ(rock.poisson_ratio, 0.2);
  EXPECT_DOUBLE_EQ(rock.bulk_modulus, 10e9 / 1.8);
  EXPECT_DOUBLE_EQ(rock.shear_modulus, 10e9 / 2.4);
  EXPECT_EQ(rock.influence.kind, InfluenceKind::gaussian);
  EXPECT_DOUBLE_EQ(rock.influence.alpha, 0.5);
  EXPECT_EQ(rock.fracture.kind, FractureSpec::Kind::energy);
  EXPECT_DOUBLE_EQ(rock.fracture.value, 22.9);
  EXPECT_EQ(rock.fracture.calibration, FractureSpec::Calibration::none);
  EXPECT_EQ(rock.source.line, 10);
  EXPECT_EQ(rock.source.key, "materials.rock");
  const MaterialSpec& steel = s.materials.at("steel");
  EXPECT_EQ(steel.model, SolidModel::pmb);
  EXPECT_DOUBLE_EQ(steel.poisson_ratio, 0.25);  // implied by pmb
  EXPECT_DOUBLE_EQ(steel.bulk_modulus, 200e9 / 1.5);
  EXPECT_EQ(steel.influence.kind, InfluenceKind::constant);
  EXPECT_EQ(steel.fracture.kind, FractureSpec::Kind::critical_stretch);

  ASSERT_EQ(s.bodies.size(), 2u);
  const BodySpec& plate = s.bodies[0];
  EXPECT_EQ(plate.name, "plate");
  EXPECT_EQ(plate.material, "rock");
  EXPECT_FALSE(plate.rigid);
  EXPECT_TRUE(plate.region->contains(Vec3(0.01, 0.01, 0), 2));
  EXPECT_FALSE(plate.region->contains(Vec3(0.05, 0.05, 0), 2));  // the hole
  EXPECT_EQ(shape_of<DifferenceShape>(plate.region).minus.size(), 1u);
  const BodySpec& ring = s.bodies[1];
  EXPECT_TRUE(ring.rigid);
  EXPECT_EQ(ring.initial_velocity, Vec3(1, -2, 0));
  const auto& annulus = shape_of<CylinderShape>(ring.region);
  EXPECT_DOUBLE_EQ(annulus.inner_radius, 0.01);
  EXPECT_DOUBLE_EQ(annulus.radius, 0.02);
  EXPECT_EQ(ring.source.line, 34);

  ASSERT_EQ(s.precracks.size(), 1u);
  EXPECT_EQ(s.precracks[0].a, Vec3(0, 0.05, 0));
  EXPECT_EQ(s.precracks[0].b, Vec3(0.02, 0.05, 0));

  ASSERT_EQ(s.boundaries.size(), 3u);
  EXPECT_EQ(s.boundaries[0].name, "bc0");
  EXPECT_TRUE(s.boundaries[0].fixed[0] && s.boundaries[0].fixed[1] && !s.boundaries[0].fixed[2]);
  EXPECT_TRUE(s.boundaries[0].body.empty());
  const BoundarySpec& pull = s.boundaries[1];
  EXPECT_EQ(pull.name, "pull");
  EXPECT_EQ(pull.body, "plate");
  EXPECT_FALSE(pull.velocity[0].has_value());
  ASSERT_TRUE(pull.velocity[1].has_value());
  EXPECT_DOUBLE_EQ(*pull.velocity[1], 0.01);
  EXPECT_EQ(pull.body_force, Vec3(1e6, 0, 0));
  EXPECT_EQ(pull.ramp_steps, 400);
  EXPECT_TRUE(pull.no_fail);
  EXPECT_DOUBLE_EQ(shape_of<BoxShape>(pull.region).min.y(), 0.099);  // alias -> top
  EXPECT_EQ(s.boundaries[2].name, "bc2");
  EXPECT_EQ(shape_of<UnionShape>(s.boundaries[2].region).parts.size(), 2u);

  EXPECT_EQ(s.gravity, Vec3(0, -9.8, 0));
  EXPECT_DOUBLE_EQ(s.damping, 5);
  ASSERT_EQ(s.probes.size(), 2u);
  EXPECT_EQ(s.probes[0].name, "tip");
  EXPECT_EQ(s.probes[0].field, "displacement");
  EXPECT_EQ(s.probes[1].name, "probe1");
  EXPECT_EQ(s.probes[1].field, "damage");

  ASSERT_TRUE(s.time.steps.has_value());
  EXPECT_EQ(*s.time.steps, 1000);  // written as 1e3
  EXPECT_FALSE(s.time.end_time.has_value());
  ASSERT_TRUE(s.time.dt.has_value());
  EXPECT_DOUBLE_EQ(*s.time.dt, 1e-8);
  EXPECT_DOUBLE_EQ(s.time.safety_factor, 0.8);
  EXPECT_EQ(s.output.frame_every, 100);
  EXPECT_EQ(s.output.series_every, 100);  // follows frame_every
  EXPECT_EQ(s.output.fields, (std::vector<std::string>{"damage", "displacement"}));
}

TEST(CaseReader, Full3D) {
  const CaseSpec s = read(kCase3D);
  EXPECT_EQ(s.dimension, 3);
  const MaterialSpec& glass = s.materials.at("glass");
  EXPECT_NEAR(glass.bulk_modulus, 40e9, 1e-3);
  EXPECT_NEAR(glass.shear_modulus, 30e9, 1e-3);
  EXPECT_NEAR(glass.youngs_modulus, 9 * 40e9 * 30e9 / (120e9 + 30e9), 1e-3);
  EXPECT_NEAR(glass.poisson_ratio, (120e9 - 60e9) / (2 * 150e9), 1e-15);
  EXPECT_EQ(glass.influence.kind, InfluenceKind::inverse_distance);
  EXPECT_EQ(glass.fracture.kind, FractureSpec::Kind::toughness);
  EXPECT_DOUBLE_EQ(glass.fracture.value, 0.75e6);
  EXPECT_EQ(glass.fracture.calibration, FractureSpec::Calibration::lattice);  // the default
  ASSERT_EQ(s.precracks.size(), 2u);
  EXPECT_DOUBLE_EQ(s.precracks[1].radius, 0.005);
  EXPECT_DOUBLE_EQ(s.precracks[1].edge1[1], 1.0);  // the normal, normalised

  const RegionPtr& block = s.bodies[0].region;
  ASSERT_TRUE(s.bodies[0].initial_displacement_gradient.has_value());
  Mat<3> h;
  h << 1e-6, 0, 0, 0, 0, 2e-6, 0, 2e-6, -0.5e-6;  // rows as written
  EXPECT_EQ(*s.bodies[0].initial_displacement_gradient, h);
  EXPECT_EQ(s.bodies[0].initial_displacement_origin, Vec3::Zero());  // default
  EXPECT_TRUE(block->contains(Vec3(0.05, 0.055, 0.01), 3));  // in the cylinder part
  EXPECT_FALSE(block->contains(Vec3(0.05, 0.065, 0.01), 3));
  const auto& pipe = shape_of<CylinderShape>(s.bodies[1].region);
  EXPECT_EQ(pipe.axis, Vec3(0, 1, 0));  // normalised
  EXPECT_DOUBLE_EQ(pipe.inner_radius, 0.01);
  EXPECT_DOUBLE_EQ(pipe.axial_min, -0.05);
  EXPECT_TRUE(s.bodies[1].rigid);

  ASSERT_EQ(s.precracks.size(), 2u);
  EXPECT_EQ(s.precracks[0].a, Vec3(0, 0.025, 0));
  EXPECT_EQ(s.precracks[0].edge1, Vec3(0.02, 0, 0));
  EXPECT_EQ(s.precracks[0].edge2, Vec3(0, 0, 0.02));
  EXPECT_TRUE(s.boundaries[0].fixed[2]);
  EXPECT_EQ(s.boundaries[1].name, "bc1");
  EXPECT_DOUBLE_EQ(*s.boundaries[1].velocity[2], -1);
  EXPECT_TRUE(std::holds_alternative<EverywhereShape>(s.boundaries[1].region->shape));
  EXPECT_FALSE(s.time.steps.has_value());
  EXPECT_DOUBLE_EQ(*s.time.end_time, 1e-4);
  EXPECT_DOUBLE_EQ(s.time.safety_factor, 0.5);
  EXPECT_EQ(s.output.frame_every, 0);
  EXPECT_EQ(s.output.series_every, 7);
}

TEST(CaseReader, DefaultsAreFilled) {
  const CaseSpec s = read(kMinimal);
  EXPECT_DOUBLE_EQ(s.thickness, 1.0);
  EXPECT_DOUBLE_EQ(s.horizon_factor, 3.0);
  EXPECT_DOUBLE_EQ(s.lattice_angle_deg, 0);
  EXPECT_EQ(s.lattice_origin, Vec3::Zero());
  EXPECT_TRUE(s.partial_volumes);
  const MaterialSpec& m = s.materials.at("m");
  EXPECT_EQ(m.model, SolidModel::lps);
  EXPECT_EQ(m.influence.kind, InfluenceKind::gaussian);
  EXPECT_DOUBLE_EQ(m.influence.alpha, 0.4);
  EXPECT_EQ(m.fracture.kind, FractureSpec::Kind::none);
  EXPECT_EQ(s.bodies[0].name, "body0");
  EXPECT_FALSE(s.bodies[0].rigid);
  EXPECT_EQ(s.bodies[0].initial_velocity, Vec3::Zero());
  EXPECT_FALSE(s.bodies[0].initial_displacement_gradient.has_value());
  EXPECT_TRUE(s.precracks.empty() && s.boundaries.empty() && s.probes.empty());
  EXPECT_EQ(s.gravity, Vec3::Zero());
  EXPECT_DOUBLE_EQ(s.damping, 0);
  EXPECT_FALSE(s.time.dt.has_value());
  EXPECT_DOUBLE_EQ(s.time.safety_factor, 0.8);
  EXPECT_EQ(s.output.frame_every, 0);
  EXPECT_EQ(s.output.series_every, 0);  // both 0: stays 0
  EXPECT_TRUE(s.output.fields.empty());
}

// Structural equality of two regions, bit for bit.
void expect_same_region(const RegionPtr& a, const RegionPtr& b) {
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->shape.index(), b->shape.index());
  if (auto* x = std::get_if<BoxShape>(&a->shape)) {
    EXPECT_EQ(x->min, shape_of<BoxShape>(b).min);
    EXPECT_EQ(x->max, shape_of<BoxShape>(b).max);
  } else if (auto* c = std::get_if<CylinderShape>(&a->shape)) {
    const auto& d = shape_of<CylinderShape>(b);
    EXPECT_EQ(c->center, d.center);
    EXPECT_EQ(c->axis, d.axis);
    EXPECT_EQ(c->radius, d.radius);
    EXPECT_EQ(c->inner_radius, d.inner_radius);
    EXPECT_EQ(c->axial_min, d.axial_min);
    EXPECT_EQ(c->axial_max, d.axial_max);
  } else if (auto* p = std::get_if<PolygonShape>(&a->shape)) {
    EXPECT_EQ(p->vertices, shape_of<PolygonShape>(b).vertices);
  } else if (auto* u = std::get_if<UnionShape>(&a->shape)) {
    ASSERT_EQ(u->parts.size(), shape_of<UnionShape>(b).parts.size());
    for (std::size_t i = 0; i < u->parts.size(); ++i)
      expect_same_region(u->parts[i], shape_of<UnionShape>(b).parts[i]);
  } else if (auto* d = std::get_if<DifferenceShape>(&a->shape)) {
    expect_same_region(d->base, shape_of<DifferenceShape>(b).base);
    ASSERT_EQ(d->minus.size(), shape_of<DifferenceShape>(b).minus.size());
    for (std::size_t i = 0; i < d->minus.size(); ++i)
      expect_same_region(d->minus[i], shape_of<DifferenceShape>(b).minus[i]);
  }
}

// Everything but regions and source positions, as comparable tuples (bit-exact doubles).
auto key_of(const MaterialSpec& m) {
  return std::tuple(m.model, m.density, m.youngs_modulus, m.poisson_ratio, m.bulk_modulus,
                    m.shear_modulus, m.influence.kind, m.influence.alpha, m.fracture.kind,
                    m.fracture.value, m.fracture.calibration);
}
auto key_of(const BodySpec& b) {
  return std::tuple(b.name, b.material, b.rigid, b.initial_velocity,
                    b.initial_displacement_gradient, b.initial_displacement_origin);
}
auto key_of(const PrecrackSpec& p) { return std::tuple(p.a, p.b, p.edge1, p.edge2, p.radius); }
auto key_of(const BoundarySpec& c) {
  return std::tuple(c.name, c.body, c.fixed[0], c.fixed[1], c.fixed[2], c.velocity[0],
                    c.velocity[1], c.velocity[2], c.body_force, c.ramp_steps, c.no_fail);
}
auto key_of(const ProbeSpec& p) { return std::tuple(p.name, p.point, p.field); }

template <class T>
void expect_same_list(const std::vector<T>& a, const std::vector<T>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(key_of(a[i]), key_of(b[i])) << "entry " << i;
    if constexpr (requires { a[i].region; }) expect_same_region(a[i].region, b[i].region);
  }
}

void expect_same_spec(const CaseSpec& a, const CaseSpec& b) {
  EXPECT_EQ(std::tuple(a.dimension, a.thickness, a.spacing, a.lattice_angle_deg, a.lattice_origin,
                       a.horizon_factor, a.partial_volumes, a.gravity, a.damping),
            std::tuple(b.dimension, b.thickness, b.spacing, b.lattice_angle_deg, b.lattice_origin,
                       b.horizon_factor, b.partial_volumes, b.gravity, b.damping));
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (const auto& [name, m] : a.materials) EXPECT_EQ(key_of(m), key_of(b.materials.at(name)));
  expect_same_list(a.bodies, b.bodies);
  expect_same_list(a.precracks, b.precracks);
  expect_same_list(a.boundaries, b.boundaries);
  expect_same_list(a.probes, b.probes);
  EXPECT_EQ(std::tuple(a.time.dt, a.time.safety_factor, a.time.end_time, a.time.steps),
            std::tuple(b.time.dt, b.time.safety_factor, b.time.end_time, b.time.steps));
  EXPECT_EQ(std::tuple(a.output.frame_every, a.output.series_every, a.output.fields),
            std::tuple(b.output.frame_every, b.output.series_every, b.output.fields));
}

// The round trip of every section, value for value through the parameter table, is
// test_case_reader_roundtrip.cpp; this one keeps the older cases' regions and fields.
TEST(CaseReader, ResolvedCaseRoundTrips) {
  for (const char* text : {kCase2D, kCase3D, kMinimal}) {
    const CaseSpec first = read(text);
    const std::string resolved = resolved_case_yaml(first);
    SCOPED_TRACE(resolved);
    const CaseSpec second = read(resolved);
    expect_same_spec(first, second);
    EXPECT_EQ(resolved_case_yaml(second), resolved);  // a fixed point
  }
}

TEST(CaseReader, ResolvedCaseQuotesOddNames) {
  const CaseSpec s = read(std::string(kMinimal) + "probes: [{name: 'a: \"b\"', point: [0, 0], field: damage},"
                                                  " {name: 'true', point: [0, 0], field: damage}]\n");
  const CaseSpec back = read(resolved_case_yaml(s));
  EXPECT_EQ(back.probes[0].name, "a: \"b\"");
  EXPECT_EQ(back.probes[1].name, "true");
}

// kMinimal's body with extra keys (one YAML flow-map fragment each).
std::string body_case(const std::string& extra, int dimension = 2) {
  return dimension == 2
             ? "dimension: 2\ndiscretization: {spacing: 0.5}\n"
               "materials: {m: {density: 1, youngs_modulus: 1, poisson_ratio: 0}}\n"
               "bodies: [{material: m, region: {box: {min: [0, 0], max: [1, 1]}}, " + extra + "}]\n"
               "time: {steps: 0}\n"
             : "dimension: 3\ndiscretization: {spacing: 0.5}\n"
               "materials: {m: {density: 1, youngs_modulus: 1, poisson_ratio: 0}}\n"
               "bodies: [{material: m, region: {box: {min: [0, 0, 0], max: [1, 1, 1]}}, " + extra + "}]\n"
               "time: {steps: 0}\n";
}

TEST(CaseReader, InitialDisplacementGradient) {
  const CaseSpec s = read(body_case("initial_displacement_gradient: [[1e-3, 2e-3], [3e-3, 4e-6]], "
                                    "initial_displacement_origin: [0.5, -1]"));
  EXPECT_EQ(*s.time.steps, 0);  // steps: 0 evaluates the initial state only
  const BodySpec& b = s.bodies[0];
  ASSERT_TRUE(b.initial_displacement_gradient.has_value());
  Mat<3> h = Mat<3>::Zero();  // 2D: zero outside the leading 2 x 2 block
  h << 1e-3, 2e-3, 0, 3e-3, 4e-6, 0, 0, 0, 0;
  EXPECT_EQ(*b.initial_displacement_gradient, h);
  EXPECT_EQ(b.initial_displacement_origin, Vec3(0.5, -1, 0));
  const CaseSpec back = read(resolved_case_yaml(s));
  EXPECT_EQ(key_of(back.bodies[0]), key_of(b));

  struct Bad {
    std::string extra, key, message;
    int dimension = 2;
  };
  const Bad cases[] = {
      {"initial_displacement_gradient: 1e-6", "bodies.0.initial_displacement_gradient", "2 x 2 matrix"},
      {"initial_displacement_gradient: [[1, 0]]", "bodies.0.initial_displacement_gradient", "got 1 rows"},
      {"initial_displacement_gradient: [1e-6, 0]", "bodies.0.initial_displacement_gradient.0",
       "row 0 of the matrix"},
      {"initial_displacement_gradient: [[1, 0], [0]]", "bodies.0.initial_displacement_gradient.1",
       "got 1 numbers"},
      {"initial_displacement_gradient: [[1, 0], [0, x]]", "bodies.0.initial_displacement_gradient.1.1",
       "expected a number"},
      {"initial_displacement_gradient: [[1, 0], [0, 1]]", "bodies.0.initial_displacement_gradient",
       "3 x 3 matrix", 3},
      {"initial_displacement_gradient: [[-1, 0], [0, 0]]", "bodies.0.initial_displacement_gradient",
       "inverts the body"},
      {"initial_displacement_origin: [0, 0]", "bodies.0.initial_displacement_origin",
       "only with initial_displacement_gradient"},
      {"initial_displacement_gradient: [[0, 0], [0, 0]], initial_displacement_origin: [0, 0, 0]",
       "bodies.0.initial_displacement_origin", "vector [x, y]"},
      {"rigid: true, initial_displacement_gradient: [[0, 0], [0, 0]]",
       "bodies.0.initial_displacement_gradient", "rigid body"},
  };
  for (const Bad& bad : cases) {
    SCOPED_TRACE(bad.extra);
    const InputError e = read_error(body_case(bad.extra, bad.dimension));
    EXPECT_EQ(e.key(), bad.key);
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find(bad.message), std::string::npos) << e.what();
  }
}

TEST(ElasticConstants, AllPairs) {
  using case_detail::ElasticKey;
  const double E = 10e9, nu = 0.2, K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu));
  const std::pair<ElasticKey, double> all[] = {{ElasticKey::youngs_modulus, E},
                                               {ElasticKey::poisson_ratio, nu},
                                               {ElasticKey::bulk_modulus, K},
                                               {ElasticKey::shear_modulus, G}};
  int pairs = 0;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (i == j) continue;
      const auto c = case_detail::elastic_from_pair(all[i].first, all[i].second, all[j].first,
                                                    all[j].second);
      SCOPED_TRACE(testing::Message() << "pair " << i << ", " << j);
      EXPECT_NEAR(c.youngs_modulus, E, 1e-12 * E);
      EXPECT_NEAR(c.poisson_ratio, nu, 1e-12);
      EXPECT_NEAR(c.bulk_modulus, K, 1e-12 * K);
      EXPECT_NEAR(c.shear_modulus, G, 1e-12 * G);
      ++pairs;
    }
  }
  EXPECT_EQ(pairs, 12);  // 6 pairs, both orders
}

TEST(ElasticConstants, ThroughTheReader) {
  const char* names[] = {"youngs_modulus", "poisson_ratio", "bulk_modulus", "shear_modulus"};
  const double values[] = {72e9, 0.22, 72e9 / (3 * (1 - 0.44)), 72e9 / (2 * 1.22)};
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      const std::string text = material_case(names[i], values[i], names[j], values[j]);
      const MaterialSpec& m = read(text).materials.at("m");
      EXPECT_NEAR(m.youngs_modulus, values[0], 1e-9 * values[0]) << names[i] << " " << names[j];
      EXPECT_NEAR(m.poisson_ratio, values[1], 1e-12);
      EXPECT_NEAR(m.bulk_modulus, values[2], 1e-9 * values[2]);
      EXPECT_NEAR(m.shear_modulus, values[3], 1e-9 * values[3]);
    }
  }
}

TEST(ElasticConstants, PmbTakesOneModulusOrAConsistentPair) {
  const MaterialSpec one = read(material_case("bulk_modulus", 3e9, "", 0, "pmb")).materials.at("m");
  EXPECT_DOUBLE_EQ(one.poisson_ratio, 0.25);
  EXPECT_DOUBLE_EQ(one.bulk_modulus, 3e9);
  EXPECT_DOUBLE_EQ(one.youngs_modulus, 4.5e9);
  const MaterialSpec pair =
      read(material_case("youngs_modulus", 3e9, "shear_modulus", 1.2e9, "pmb")).materials.at("m");
  EXPECT_EQ(pair.poisson_ratio, 0.25);
  EXPECT_EQ(pair.youngs_modulus, 3e9);  // the modulus given first is kept
  const InputError e = read_error(material_case("youngs_modulus", 3e9, "shear_modulus", 1.25e9, "pmb"));
  EXPECT_NE(std::string(e.what()).find("fixed Poisson ratio of 0.25"), std::string::npos) << e.what();
  EXPECT_EQ(e.key(), "materials.m.shear_modulus");
  // A single constant is not enough for lps, nor a lone Poisson ratio for pmb.
  EXPECT_EQ(read_error(material_case("youngs_modulus", 3e9, "", 0)).key(), "materials.m");
  EXPECT_EQ(read_error(material_case("poisson_ratio", 0.25, "", 0, "pmb")).key(), "materials.m");
}

TEST(CaseOverrides, SetValuesBeforeValidation) {
  const CaseSpec s = read(kCase2D, {"time.steps=10", "bodies.0.rigid=true", "time.safety_factor=0.5",
                                    "materials.rock.density=2600", "output.fields=[damage]",
                                    "bodies.1.region={box: {min: [0, 0], max: [2, 2]}}",
                                    "regions.top.box.max=[0.1, 0.2]"});
  EXPECT_EQ(*s.time.steps, 10);
  EXPECT_TRUE(s.bodies[0].rigid);
  EXPECT_DOUBLE_EQ(s.time.safety_factor, 0.5);
  EXPECT_DOUBLE_EQ(s.materials.at("rock").density, 2600);
  EXPECT_EQ(s.output.fields, std::vector<std::string>{"damage"});
  EXPECT_EQ(shape_of<BoxShape>(s.bodies[1].region).max, Vec3(2, 2, 0));
  EXPECT_EQ(shape_of<BoxShape>(s.boundaries[1].region).max, Vec3(0.1, 0.2, 0));
}

TEST(CaseOverrides, CreateKeysAndAppend) {
  const CaseSpec s = read(kMinimal, {"time.dt=1e-6", "output.frame_every=5", "damping=2",
                                     "boundary_conditions.0.region=everywhere_alias",
                                     "boundary_conditions.0.fixed=[y]",
                                     "regions.everywhere_alias={everywhere: {}}"});
  EXPECT_DOUBLE_EQ(*s.time.dt, 1e-6);
  EXPECT_EQ(s.output.frame_every, 5);
  EXPECT_EQ(s.output.series_every, 5);
  EXPECT_DOUBLE_EQ(s.damping, 2);
  ASSERT_EQ(s.boundaries.size(), 1u);
  EXPECT_TRUE(s.boundaries[0].fixed[1]);
}

TEST(CaseOverrides, ErrorsNameTheOverride) {
  struct Bad {
    std::string assignment, key, message;
  };
  const Bad cases[] = {
      {"materials.rock.densty=1", "materials.rock.densty", "did you mean 'density'?"},
      {"tme.steps=1", "tme.steps", "did you mean 'time'?"},
      {"bodies.x.rigid=true", "bodies.x.rigid", "numeric index"},
      {"bodies.5.rigid=true", "bodies.5.rigid", "out of range"},
      {"dimension.x=1", "dimension.x", "takes a value"},
      {"time.steps", "time.steps", "KEY=VALUE"},
      {"time.steps=[1", "time.steps", "invalid YAML"},
      {"time.steps=-1", "time.steps", "steps must be >= 0"},
      {"discretization.spacing=abc", "discretization.spacing", "expected a number"},
      {"time={stepz: 1}", "time.stepz", "did you mean 'steps'?"},
      {"materials.rock.model=pmb", "materials.rock.poisson_ratio", "fixed Poisson ratio"},
  };
  for (const Bad& bad : cases) {
    SCOPED_TRACE(bad.assignment);
    const InputError e = read_error(kCase2D, {bad.assignment});
    EXPECT_EQ(e.file(), bad.key == "materials.rock.poisson_ratio" ? "case.yaml" : "--set");
    EXPECT_EQ(e.key(), bad.key);
    EXPECT_NE(std::string(e.what()).find(bad.message), std::string::npos) << e.what();
  }
  const InputError e = read_error(kCase2D, {"discretization.spacing=-1"});
  EXPECT_EQ(std::string(e.what()),
            "--set: error: spacing must be > 0, got -1 (key: discretization.spacing)");
}

TEST(CaseOverrides, StepsAndEndTimeReplaceEachOther) {
  // A case takes exactly one of steps and end_time; --set of one replaces the other.
  const CaseSpec by_time = read(kMinimal, {"time.end_time=2e-3"});
  EXPECT_FALSE(by_time.time.steps.has_value());
  EXPECT_DOUBLE_EQ(*by_time.time.end_time, 2e-3);
  const std::string timed = std::string(kMinimal).replace(std::string(kMinimal).find("{steps: 1}"),
                                                          10, "{end_time: 1e-3}");
  const CaseSpec by_steps = read(timed, {"time.steps=7"});
  EXPECT_EQ(*by_steps.time.steps, 7);
  EXPECT_FALSE(by_steps.time.end_time.has_value());
}

TEST(CaseOverrides, UnsetRemovesAKeySoItsDefaultApplies) {
  const CaseSpec s = read_case_text(kCase2D, "case.yaml", {}, {"materials.rock.influence_alpha"});
  EXPECT_DOUBLE_EQ(s.materials.at("rock").influence.alpha, 0.4);
  // Unset first, then set: the --set wins.
  const CaseSpec both = read_case_text(kCase2D, "case.yaml", {"materials.rock.density=2700"},
                                       {"materials.rock.density"});
  EXPECT_DOUBLE_EQ(both.materials.at("rock").density, 2700);
  // Unsetting a required key is the reader's "missing required key".
  try {
    read_case_text(kMinimal, "case.yaml", {}, {"time"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("time"), std::string::npos) << e.what();
  }
  struct Bad {
    std::string path, message;
  };
  const Bad cases[] = {{"materials.rock.densty", "did you mean 'density'?"},
                       {"materials.steel.influence_alpha", "not in the case file"},
                       {"bodies.0", "not an element of a list"}};
  for (const Bad& bad : cases) {
    SCOPED_TRACE(bad.path);
    try {
      read_case_text(kCase2D, "case.yaml", {}, {bad.path});
      FAIL() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "--unset");
      EXPECT_EQ(e.key(), bad.path);
      EXPECT_NE(std::string(e.what()).find(bad.message), std::string::npos) << e.what();
    }
  }
}

TEST(CaseErrors, MessageFormatAndPosition) {
  const InputError e = read_error(std::string(kMinimal) + "damping: -1\n");
  EXPECT_EQ(std::string(e.what()), "case.yaml:6:10: error: damping must be >= 0, got -1 (key: damping)");
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.column(), 10);

  const InputError syntax = read_error("dimension: 2\ntime: {steps: 1\n");
  EXPECT_EQ(syntax.line(), 3);
  EXPECT_EQ(syntax.file(), "case.yaml");
  EXPECT_EQ(std::string(syntax.what()).rfind("case.yaml:3:", 0), 0u) << syntax.what();
}

TEST(CaseErrors, NonexistentFile) {
  try {
    read_case("/nonexistent/dir/case.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/case.yaml: error: cannot open");
    EXPECT_EQ(e.line(), 0);
  }
  EXPECT_THROW(read_case(fs::temp_directory_path().string()), InputError);  // a directory
}

TEST(CaseErrors, DefaultNamesMustStayUnique) {
  const InputError e = read_error(std::string(kMinimal) +
                                  "boundary_conditions:\n  - {name: bc1, region: {everywhere: {}}}\n"
                                  "  - {region: {everywhere: {}}}\n");
  EXPECT_EQ(e.key(), "boundary_conditions.1");
  EXPECT_EQ(e.line(), 8);
}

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

// ---- tests/bad_input: every file must fail where its first line says. ----

struct BadInput {
  fs::path path;
  int line = 0;
  std::string key;  // empty: the error names no key
};

std::vector<BadInput> bad_inputs() {
  std::vector<BadInput> out;
  for (const auto& entry : fs::directory_iterator(fs::path(PERIFRAC_SOURCE_DIR) / "tests/bad_input")) {
    BadInput bad;
    bad.path = entry.path();
    std::ifstream in(entry.path());
    std::string first, tag;
    std::getline(in, first);
    std::istringstream header(first);
    header >> tag >> tag >> bad.line >> bad.key;  // "# expect: LINE [KEY]"
    out.push_back(bad);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  return out;
}

class BadInputFile : public testing::TestWithParam<BadInput> {};

TEST_P(BadInputFile, FailsAtTheExpectedLineAndKey) {
  const BadInput& bad = GetParam();
  ASSERT_GT(bad.line, 0) << bad.path << ": first line must be '# expect: LINE [KEY]'";
  try {
    read_case(bad.path.string());
    FAIL() << bad.path << " was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.line(), bad.line) << what;
    EXPECT_GT(e.column(), 0) << what;
    if (bad.key.empty())
      EXPECT_EQ(e.key(), "") << what;
    else
      EXPECT_NE(e.key().find(bad.key), std::string::npos) << what;
    const std::string prefix = bad.path.string() + ":" + std::to_string(bad.line) + ":";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(CaseReader, BadInputFile, testing::ValuesIn(bad_inputs()),
                         [](const testing::TestParamInfo<BadInput>& param) {
                           std::string name = param.param.path.stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(CaseReader, EnoughBadInputs) { EXPECT_GE(bad_inputs().size(), 15u); }

}  // namespace
}  // namespace perifrac
