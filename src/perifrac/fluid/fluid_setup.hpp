#pragma once
// What the fluid system is built from: the fluids of the case and the few facts of the
// discretisation it shares with the solids (the lattice, the horizon, gravity). The solid
// and the coupling options are not here: the fluid does not know what it is coupled to.
#include <string>
#include <vector>

#include "perifrac/core/types.hpp"
#include "perifrac/fluid/fluid_store.hpp"
#include "perifrac/spec/case_spec.hpp"

namespace perifrac {

struct FluidSetup {
  std::string file;               // the case file, for errors that point into it
  std::vector<FluidSpec> fluids;  // every fluid; the first one's parameters are the material's
  double spacing = 0;             // dx, the lattice the fluid fills (fluids.N.spacing, or the case's)
  double horizon_factor = 3;      // delta / dx
  double thickness = 1;           // 2D: volumes are area x thickness
  double lattice_angle_deg = 0;   // 2D lattice rotation
  Vec3 lattice_origin = Vec3::Zero();
  Vec3 gravity = Vec3::Zero();

  double horizon() const { return horizon_factor * spacing; }
  static FluidSetup from_case(const CaseSpec& spec) {
    FluidSetup s;
    s.file = spec.file;
    s.fluids = spec.fluids;
    s.spacing = spec.fluid_spacing();
    s.horizon_factor = spec.horizon_factor;
    s.thickness = spec.thickness;
    s.lattice_angle_deg = spec.fluid_lattice_angle();
    s.lattice_origin = spec.fluid_lattice_origin();
    s.gravity = spec.gravity;
    return s;
  }
};

// The kernels' constants of a fluid of the case (fluid_system.cpp).
FluidMaterial fluid_material(const FluidSpec& fluid, double horizon_factor);

}  // namespace perifrac
