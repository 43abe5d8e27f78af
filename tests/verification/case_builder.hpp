#pragma once
// Builds small CaseSpecs in code, for tests that must not depend on the YAML reader.
#include <memory>

#include "perifrac/spec/case_spec.hpp"

namespace perifrac::testing {

inline RegionPtr box_region(const Vec3& lo, const Vec3& hi) {
  auto region = std::make_shared<Region>();
  region->shape = BoxShape{lo, hi};
  return region;
}

// A single block of `cells` lattice cells per side (x, y[, z]) at spacing dx.
inline CaseSpec block_case(int dimension, const Eigen::Vector3i& cells, double dx,
                           SolidModel model, InfluenceKind influence, double nu,
                           double horizon_factor = 3.0, double angle_deg = 0.0) {
  CaseSpec spec;
  spec.file = "<test>";
  spec.dimension = dimension;
  spec.spacing = dx;
  spec.horizon_factor = horizon_factor;
  spec.lattice_angle_deg = angle_deg;
  MaterialSpec material;
  material.name = "m";
  material.model = model;
  material.density = 2000;
  material.youngs_modulus = 10e9;
  material.poisson_ratio = nu;
  material.bulk_modulus = material.youngs_modulus / (3 * (1 - 2 * nu));
  material.shear_modulus = material.youngs_modulus / (2 * (1 + nu));
  material.influence.kind = influence;
  spec.materials["m"] = material;
  BodySpec body;
  body.name = "block";
  body.material = "m";
  const Vec3 hi(cells[0] * dx, cells[1] * dx, dimension == 3 ? cells[2] * dx : 0.0);
  body.region = box_region(Vec3::Zero(), hi);
  spec.bodies.push_back(body);
  spec.time.steps = 1;
  return spec;
}

}  // namespace perifrac::testing
