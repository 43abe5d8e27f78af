#pragma once
#include <vector>

#include "perifrac/spec/case_spec.hpp"
#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/bond_family.hpp"
#include "perifrac/solid/material_law.hpp"

namespace perifrac {

// Families: every other point of the same body with |xi| <= horizon, minus bonds
// that cross a precrack (a bond through a crack end is kept at half weight,
// precrack_cut_share). Rigid points get no bonds. Weights are omega * beta * (1 - cut share).
// Also fills points.weighted_volume (m = sum omega beta |xi|^2 V'). With `cut_by_precracks`,
// fills it with the shares the precracks took, as broken bonds (weight omega beta cut share,
// intact 0): the crack's faces for solid/crack_opening, which are not in the families.
// options_by_body[b]: the horizon and lattice of body b's points (each body at its own
// spacing, issue 18); bonds never join two bodies, so each family is one lattice's.
template <int D>
BondFamilies build_bonds(PointStore<D>& points, const std::vector<MaterialLaw>& laws,
                         const std::vector<PrecrackSpec>& precracks,
                         const std::vector<BondBuildOptions>& options_by_body,
                         BondFamilies* cut_by_precracks = nullptr);

// The share of the bond p-q cut by the precrack (segment in 2D, parallelogram in 3D):
// 0 (it does not cross), 1 (it crosses inside), 1/2 through an end (an edge in 3D), the
// corner's angle / 2 pi through a corner. build_bonds weights a bond by 1 - share.
double precrack_cut_share(const Vec3& p, const Vec3& q, const PrecrackSpec& crack, int dimension);

// True if the segment p-q crosses the closed precrack (precrack_cut_share > 0).
bool bond_crosses_precrack(const Vec3& p, const Vec3& q, const PrecrackSpec& crack, int dimension);

}  // namespace perifrac
