#pragma once
#include <vector>

#include "perifrac/app/case_spec.hpp"
#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/bond_family.hpp"
#include "perifrac/solid/material_law.hpp"

namespace perifrac {

// Families: every other point of the same body with |xi| <= horizon, minus bonds
// that cross a precrack. Rigid points get no bonds. Weights are omega * beta.
// Also fills points.weighted_volume (m = sum omega beta |xi|^2 V').
template <int D>
BondFamilies build_bonds(PointStore<D>& points, const std::vector<MaterialLaw>& laws,
                         const std::vector<PrecrackSpec>& precracks,
                         const BondBuildOptions& options);

// True if the segment p-q crosses the precrack (segment in 2D, parallelogram in 3D).
bool bond_crosses_precrack(const Vec3& p, const Vec3& q, const PrecrackSpec& crack, int dimension);

}  // namespace perifrac
