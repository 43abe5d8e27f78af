#pragma once
// Shared by the case-reader tests (test_case_reader*.cpp): a full 2D case, the smallest
// valid case, reading from text and a region's shape.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "perifrac/core/error.hpp"
#include "perifrac/geometry/region.hpp"
#include "perifrac/io/case_reader.hpp"

namespace perifrac::case_test {

// A 2D case with every section of the solid, values away from the defaults.
inline const char* kCase2D = R"(dimension: 2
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

inline const char* kMinimal = R"(dimension: 2
discretization: {spacing: 0.5}
materials: {m: {density: 1, youngs_modulus: 1, poisson_ratio: 0}}
bodies: [{material: m, region: {box: {min: [0, 0], max: [1, 1]}}}]
time: {steps: 1}
)";

inline CaseSpec read(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return read_case_text(text, "case.yaml", overrides);
}

inline InputError read_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    read(text, overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("", 0, 0, "", "");
}


template <class S>
const S& shape_of(const RegionPtr& r) {
  return std::get<S>(r->shape);
}

}  // namespace perifrac::case_test
