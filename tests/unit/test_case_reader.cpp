// The case-file reader: valid cases, defaults and the resolved case of the older cases.
// Elsewhere: test_case_reader_{body,elastic,overrides,fluid,static,bad_input,roundtrip}.cpp.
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
#include "case_reader_support.hpp"

namespace perifrac {
namespace {

using namespace case_test;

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

}  // namespace
}  // namespace perifrac
