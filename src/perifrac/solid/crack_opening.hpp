#pragma once
// Where the crack is and how far it is open, from the broken bonds (issue 16, part 1).
// A point with broken bonds lies on a crack face; the broken bonds cross the crack, so
// their reference directions, weighted by omega V, point across it: their normalised sum
// is the face's normal n_i (from the point towards the other face). The opening at i is the
// displacement jump across the crack along n, with the elastic strain of the bond taken
// out:
//   w_i = sum_k w_k V_j [(y_j - y_i) - Fbar_k xi_k] . n_i / sum_k w_k V_j
// over the broken bonds k = (i, j), Fbar_k = (F_i + F_j)/2 the non-local deformation
// gradients of the two ends over their intact bonds (identity where a family is too
// damaged to define one). So w is not limited by the spacing: a face pair opened by
// 1e-6 dx reads 1e-6 dx, one opened by 3 dx reads 3 dx.
#include <cstdint>
#include <vector>

#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/bond_family.hpp"

namespace perifrac {

template <int D>
struct CrackOpening {
  std::vector<double> opening;     // w [m]; 0 off the crack
  std::vector<Vec<D>> normal;      // unit n (zero off the crack)
  std::vector<std::uint8_t> face;  // 1: the point has broken bonds (a crack face point)
  // F over the intact bonds, computed for the face points and their broken partners only
  // (identity elsewhere).
  std::vector<Mat<D>> gradient;
};

// Whether `precrack_cut` holds lists for the owned points (empty when no precrack cut a bond;
// with mirror images or ghosts it covers more points than the owned).
inline bool has_precrack_lists(const BondFamilies& precrack_cut, std::size_t owned) {
  return precrack_cut.offset.size() >= owned + 1;
}

// Over the owned points; ghosts (mirror images) carry no bonds and read 0. The broken
// bonds are those of `bonds` and every bond of `precrack_cut` (build_bonds' shares cut by
// the precracks, which the families do not hold).
template <int D>
CrackOpening<D> measure_crack_opening(const PointStore<D>& points, const BondFamilies& bonds,
                                      const BondFamilies& precrack_cut);

// The non-local deformation gradient of each point over its intact bonds,
// F = (sum w Y (x) xi V) K^-1, K = sum w xi (x) xi V; identity where K is singular
// (fewer than D independent intact bonds). With `only`, just where only[i] != 0.
template <int D>
Mat<D> intact_deformation_gradient(const PointStore<D>& points, const BondFamilies& bonds, Index i);
template <int D>
std::vector<Mat<D>> intact_deformation_gradients(const PointStore<D>& points,
                                                 const BondFamilies& bonds,
                                                 const std::vector<std::uint8_t>* only = nullptr);

}  // namespace perifrac
