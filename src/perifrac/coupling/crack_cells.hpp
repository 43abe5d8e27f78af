#pragma once
// The crack as cells of the crack flow (issue 16; docs/coupling.md, "Crack cells"): every
// broken (or precrack-cut) nearest-neighbour bond i-j (|xi| = dx) crosses the crack once,
// so it is one cell of the gap between the faces, at the bond's midpoint:
//   normal n  the mean of the two ends' crack normals (solid/crack_opening), oriented i -> j
//   opening   w = [(y_j - y_i) - Fbar xi] . n      (not limited by dx)
//   area      A = (V_i / dx) |n . xi/|xi||          (2D: dx t |cos|, 3D: dx^2 |cos|)
// On a lattice a straight crack crosses |n_e|/dx bonds of direction e per unit length, so the
// areas add up to the crack's area (2D: length x thickness). A pressure p in cell k pushes
// the faces apart: force p A n on j and -p A n on i (as force densities over V), so the
// faces carry exactly p x area and the solid as a whole nothing.
// Links join cells whose midpoints are within 1.5 dx (neighbours along the crack).
#include <cstdint>
#include <vector>

#include "perifrac/comm/communicator.hpp"
#include "perifrac/coupling/crack_faces.hpp"
#include "perifrac/fluid/crack_flow.hpp"
#include "perifrac/model/point_store.hpp"
#include "perifrac/neighbors/bond_family.hpp"

namespace perifrac {

template <int D>
struct CrackCells {
  struct Cell {
    Index i = 0, j = 0;  // the bond's ends: rows of `faces` (i before j in the whole order)
    Vec<D> midpoint = Vec<D>::Zero();  // reference configuration
    Vec<D> normal = Vec<D>::Zero();    // unit, from i's side to j's
    double opening = 0;                // w [m]
    double area = 0;                   // A [m^2]
  };
  std::vector<Cell> cells;
  CrackFaces<D> faces;  // the cells' ends, every rank's (crack_faces.hpp)

  // One rank: the cells of the current configuration from the store. The areas carry the
  // 2D thickness through the points' volumes.
  void build(const PointStore<D>& points, const BondFamilies& bonds, const BondFamilies& precrack_cut,
             double spacing);
  // Collective. The faces brought up to date (their static data again when the broken bonds
  // changed: broken_count, a count that grows with every break, differs from the last one),
  // then the cells: rebuilt when the faces were, else their openings refreshed (the cells,
  // their normals, areas and midpoints depend on the broken bonds alone).
  void update(const PointStore<D>& points, const BondFamilies& bonds, const BondFamilies& precrack_cut,
              double spacing, std::int64_t broken_count, const std::vector<Index>& serial_of_local = {},
              std::int64_t real_points = -1, const Communicator& comm = Communicator::world());
  // The crack-flow network of these cells: opening w (clamped at min_opening: a closed cell
  // still joins its neighbours), area A, links within 1.5 dx of width b (2D: thickness;
  // 3D: dx) and the mean opening of their two cells.
  CrackFlowNetwork network(double spacing, double thickness, double min_opening) const;
  // force[i] += -p_k A_k n_k / V_i, force[j] += p_k A_k n_k / V_j for every cell k, on the
  // ends this rank owns, except a detached end (no intact bond: crack_faces.hpp), which the
  // fluid surrounds; a cell with one then loads only its other face.
  void add_pressure_forces(const std::vector<double>& pressure, const PointStore<D>& points,
                           std::vector<Vec<D>>& force_density) const;

 private:
  void build_cells(double spacing);
  void refresh_openings();
};

}  // namespace perifrac
