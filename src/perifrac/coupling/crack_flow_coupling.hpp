#pragma once
// The crack flow coupled to the solid (coupling.crack_flow: lubrication; docs/coupling.md,
// "Crack flow"): at each force evaluation the crack cells are rebuilt from the broken bonds
// at the current configuration, the lubrication equation is solved on their network with
// the inlet cell held at its pressure, and the cells' pressures load the crack faces.
// First cut: the static solver only, where the flow has reached its steady state at every
// iteration (the fictitious relaxation has no time to resolve the flow in).
#include <vector>

#include "perifrac/coupling/crack_cells.hpp"
#include "perifrac/fluid/fluid_store.hpp"

namespace perifrac {

struct CrackFlowOptions {
  FluidMaterial material;  // the fluid's EoS and viscosity
  Vec3 inlet = Vec3::Zero();
  double inlet_pressure = 0;
  double spacing = 0;
  double thickness = 1;  // 2D
};

template <int D>
class CrackFlowCoupling {
 public:
  explicit CrackFlowCoupling(CrackFlowOptions options) : options_(std::move(options)) {}

  // The cells at the current configuration and their steady pressures.
  void evaluate(const PointStore<D>& points, const BondFamilies& bonds, const BondFamilies& precrack_cut);
  // force (density) += the pressure loads on the crack faces of the last evaluate().
  void add_loads(const PointStore<D>& points, std::vector<Vec<D>>& force) const;

  const CrackCells<D>& cells() const { return cells_; }
  const std::vector<double>& pressure() const { return pressure_; }
  // The pressure on each point's crack face (the largest of its cells), 0 off the crack.
  std::vector<double> point_pressure(std::size_t points) const;
  // Volume of the open crack cells reached by the inlet's pressure [m^3] (2D: x thickness).
  double filled_volume() const;

 private:
  CrackFlowOptions options_;
  CrackCells<D> cells_;
  std::vector<double> pressure_;
};

}  // namespace perifrac
