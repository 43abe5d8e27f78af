#pragma once
// The crack flow coupled to the solid (coupling.crack_flow: lubrication; docs/coupling.md,
// "Crack flow"): at each force evaluation the crack cells are rebuilt from the broken bonds
// at the current configuration and their pressures load the crack faces.
//  static solver (evaluate): the flow has reached its steady state at every iteration, the
//    inlet cell held at its pressure (the fictitious relaxation has no time to resolve in);
//  dynamic solver (advance): the fluid mass of every cell is the state, kept by bond from
//    step to step (a cell is a broken bond, and a broken bond stays broken), advanced by
//    fluid/crack_fluid_step with the injection (a mass source in the inlet cell) or the
//    inlet pressure; the pressures are implicit in the solid's next step (the cells' volume
//    at the next step, with the opening the pressures themselves cause in it), which keeps
//    a stiff fluid in a thin crack stable at the solid's step.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "perifrac/coupling/crack_cells.hpp"
#include "perifrac/coupling/crack_mouths.hpp"
#include "perifrac/fluid/crack_fluid_step.hpp"
#include "perifrac/fluid/fluid_store.hpp"

namespace perifrac {

struct CrackFlowOptions {
  FluidMaterial material;  // the fluid's EoS and viscosity
  Vec3 inlet = Vec3::Zero();
  std::optional<double> inlet_pressure;  // the inlet cell held at this pressure [Pa]
  std::optional<double> injection_rate;  // or fed at this volume rate (at rho(0)) [m^3/s]
  double spacing = 0;
  double thickness = 1;  // 2D
};

template <int D>
class CrackFlowCoupling {
 public:
  explicit CrackFlowCoupling(CrackFlowOptions options) : options_(std::move(options)) {}

  // Static: the cells at the current configuration and their steady pressures.
  // broken_count: a count that grows with every broken bond (CrackCells::update; -1: rebuild).
  void evaluate(const PointStore<D>& points, const BondFamilies& bonds, const BondFamilies& precrack_cut,
                std::int64_t broken_count = -1);
  // Dynamic: the cells at the current configuration and one step dt of their fluid (dt = 0:
  // the pressures of the stored masses, nothing moves).
  // mouths (coupling.crack_feed: points): every open cell a fluid point touches is held at
  // the points' pressure; mouth_deliveries() then lists what each delivered, for the caller
  // to take from those points.
  void advance(double dt, const PointStore<D>& points, const BondFamilies& bonds, const BondFamilies& precrack_cut,
               std::int64_t broken_count = -1, const CrackMouths<D>* mouths = nullptr);
  // A distributed run: the whole-store index of each local point and the whole store's real
  // points (the cells' ends are gathered from every rank: crack_faces.hpp).
  void distribute(std::vector<Index> serial_of_local, std::int64_t real_points) {
    serial_of_local_ = std::move(serial_of_local);
    real_points_ = real_points;
  }
  // While held (the in-situ phase), the inlet neither feeds nor holds a pressure.
  void hold_inlet(bool held) { inlet_held_ = held; }
  // The last advance's mouths: (the cell's current midpoint, the mass it delivered [kg]).
  const std::vector<std::pair<Vec<D>, double>>& mouth_deliveries() const { return mouth_deliveries_; }
  // How many cells the points fed in the last advance (what they gave: injected_volume()).
  std::size_t mouth_cells() const { return mouth_deliveries_.size(); }
  // How many of those the last advance fed what their points could give instead of holding
  // them at the points' pressure (holding would have drawn the points below rho(p_b)).
  std::size_t fed_mouth_cells() const { return fed_mouths_; }
  // force (density) += the pressure loads on the crack faces of the last evaluation.
  void add_loads(const PointStore<D>& points, std::vector<Vec<D>>& force) const;

  const CrackCells<D>& cells() const { return cells_; }
  const std::vector<double>& pressure() const { return pressure_; }
  // The pressure on each point's crack face (the largest of its cells), 0 off the crack.
  std::vector<double> point_pressure(std::size_t points) const;
  // Volume of the open cells holding fluid at a pressure [m^3] (2D: x thickness).
  double filled_volume() const;
  // Dynamic mass balance [kg]: fed through the inlet (source or held pressure) and stored.
  double injected_mass() const { return injected_mass_; }
  double stored_mass() const;
  // The stored fluid's volume at rho(0) [m^3], and by how much compression shrinks it in
  // the filled cells (sum V p / K_a) [m^3].
  double stored_volume() const;
  double injected_volume() const;
  double compressed_volume() const;
  // The state a checkpoint holds (app/simulation_state.cpp): each cell's mass by its bond
  // (sorted, so the file does not depend on the hash map's order) and the injected mass.
  // The cells themselves are rebuilt from the broken bonds at the next evaluation.
  template <class F>
  void for_each_state(F&& f) {
    std::vector<std::int64_t> bonds;
    std::vector<double> masses;
    for (const auto& entry : mass_by_bond_) bonds.push_back(static_cast<std::int64_t>(entry.first));
    std::sort(bonds.begin(), bonds.end());
    for (std::int64_t bond : bonds) masses.push_back(mass_by_bond_.at(static_cast<std::uint64_t>(bond)));
    f("bond_keys", bonds);
    f("bond_masses", masses);
    f("injected_mass", injected_mass_);
    mass_by_bond_.clear();
    for (std::size_t k = 0; k < bonds.size() && k < masses.size(); ++k)
      mass_by_bond_[static_cast<std::uint64_t>(bonds[k])] = masses[k];
    cells_.faces.built_for = -1;  // rebuild the cells at the next evaluation
  }
  // The pressure in the inlet cell [Pa] (0 before any cell exists).
  double inlet_pressure() const;
  // The opening of the inlet cell [m] (0 before any cell exists): the mouth opening.
  double inlet_opening() const;
  // How far the crack and its fluid reach from the inlet [m]: the largest distance from
  // crack_inlet to a cell's midpoint (reference configuration), over every cell and over
  // the cells full of fluid (static: at a pressure > 0).
  double crack_reach() const;
  double fluid_reach() const;

 private:
  CrackFlowNetwork open_network(bool drain_closed_cells) const;
  CrackStorage next_step_storage(double dt) const;
  std::size_t inlet_cell() const;

  CrackFlowOptions options_;
  std::vector<Index> serial_of_local_;  // empty on one rank
  std::int64_t real_points_ = -1;       // -1: the store's owned points
  bool inlet_held_ = false;
  CrackCells<D> cells_;
  std::vector<double> pressure_;
  std::vector<double> mass_;  // per cell of cells_ (dynamic)
  std::vector<double> bulk_;            // K_a per cell of cells_ (dynamic)
  std::vector<double> storage_volume_;  // V_a* per cell of cells_ (dynamic)
  std::vector<std::uint8_t> filled_;    // per cell of cells_ (dynamic)
  std::unordered_map<std::uint64_t, double> mass_by_bond_;
  double injected_mass_ = 0;
  std::vector<std::pair<Vec<D>, double>> mouth_deliveries_;
  std::size_t fed_mouths_ = 0;
};

}  // namespace perifrac
