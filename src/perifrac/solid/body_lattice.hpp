#pragma once
// Each body on its own lattice (issue 18; docs/case-file.md, "bodies"): its spacing,
// horizon, lattice frame and cell volume, and the material law its points use.
//
// A law depends on the horizon (the micromodulus, the continuum weighted volume, the
// lattice calibration of s_c), so a material used at two horizons has two laws. Laws
// [0, materials) are the materials at the case's discretization, in the materials' order:
// a case on one lattice numbers its laws as it numbers its materials, as before.
#include <map>
#include <string>
#include <vector>

#include "perifrac/neighbors/bond_family.hpp"
#include "perifrac/solid/material_law.hpp"
#include "perifrac/spec/case_spec.hpp"

namespace perifrac {

struct BodyLattice {
  double spacing = 0;         // dx [m]
  double horizon_factor = 3;  // m = delta / dx
  double horizon = 0;         // delta [m]
  double angle_deg = 0;       // 2D rotation of the lattice
  Vec3 origin = Vec3::Zero();
  double cell_volume = 0;     // dx^3, or dx^2 x thickness in 2D [m^3]
  int law = 0;                // index into LatticePlan::laws
  // Points from a file or jittered (docs/case-file.md, "Irregular bodies"): no lattice
  // cells, so no partial volumes and no wall samples; a point file's volumes are its own.
  bool irregular = false;
  // The law of every material a point file names, at this body's horizon.
  std::map<std::string, int> point_laws;
};

struct LatticePlan {
  std::vector<MaterialLaw> laws;
  std::vector<int> law_material;  // each law's material (index in the case's materials order)
  std::vector<BodyLattice> bodies;
  // The bond builder's options of each body.
  std::vector<BondBuildOptions> bond_options(bool partial_volumes) const;
  // The widest horizon (plus the partial-volume reach of its cells) over every body.
  double widest_reach(int dimension, bool partial_volumes) const;
};

// Throws std::invalid_argument where make_material_law does (the reader refuses such a
// case first, with its place in the file).
LatticePlan plan_lattices(const CaseSpec& spec);

}  // namespace perifrac
