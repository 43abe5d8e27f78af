#pragma once
// Where the fluid's points meet the crack flow (coupling.crack_feed: points; docs/coupling.md,
// "Crack flow fed by the fluid's points"). A crack cell whose current midpoint lies within
// `radius` of free fluid points whose mean pressure is above p_b is a mouth: the crack flow
// holds it at that pressure (points at or below p_b have nothing to give: no mouth, the cell
// is a free one), and the mass the held cell delivers into the crack is taken from those
// same points, each in proportion to what it holds above rho(p_b) (split among the mouths
// it feeds), at its volume (its density falls by its share over its volume), so points +
// crack conserve the fluid's mass exactly.
// Held fluid points (hold_pressure) are reservoirs of fixed density, and an inflow's buffer a
// piston of one state: they do not feed (the free points downstream of a buffer do).
#include <optional>
#include <utility>
#include <vector>

#include "perifrac/fluid/fluid_store.hpp"
#include "perifrac/neighbors/cell_grid.hpp"

namespace perifrac {

template <int D>
class CrackMouths {
 public:
  // The points as they stand (positions and densities); radius: how close a cell's midpoint
  // must be to a point for the point to feed it [m].
  CrackMouths(const FluidPoints<D>& points, const FluidMaterial& material, double radius);

  // The mean pressure above p_b of the free points within radius of `at`; nothing if there
  // are none or it is not above 0.
  std::optional<double> pressure(const Vec<D>& at) const;
  // Takes each mouth's mass [kg] (at, mass) from the free points within radius of it, at their
  // volumes (at a mouth, pressure() found them: the same points). A point that feeds c of the
  // mouths offers each its mass above rho(p_b) V over c, and a mouth takes from its points in
  // proportion to their offers, so a mouth that asks no more than available() gives it draws
  // no point below rho(p_b); a negative mass (a mouth that gives) is shared by volume.
  void take(FluidPoints<D>& points, const std::vector<std::pair<Vec<D>, double>>& mouths) const;
  // What each of these mouths can take from its points without drawing any below rho(p_b)
  // [kg]: the sum over its feeders of their mass above rho(p_b) V, a feeder of several of
  // the mouths shared among them.
  std::vector<double> available(const std::vector<Vec<D>>& mouths) const;

 private:
  template <typename Visit>
  void for_each_feeder(const Vec<D>& at, Visit&& visit) const;
  std::vector<double> offers(const std::vector<Vec<D>>& mouths) const;

  const FluidPoints<D>& points_;
  FluidMaterial material_;
  double radius_;
  CellGrid<D> grid_;
};

}  // namespace perifrac
