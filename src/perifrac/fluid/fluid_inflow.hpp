#pragma once
// Inflow boundaries of the fluid (docs/coupling.md, "Inflow"): injection through a tube
// that lasts as long as the run. The fluid points inside an inflow region (the buffer)
// are prescribed: they move at exactly the inflow velocity (flag kFluidPrescribed, so no
// shifting), whatever force the fluid puts on them, and so push the fluid downstream as
// a piston would. Each time the buffer has advanced by one lattice period P along the
// velocity, a copy of its upstream slab (thickness P) is created behind it, so the buffer
// never runs dry. The buffer is one state: its downstream slab's density (which the
// continuity with the free fluid sets) is given to all its points every step. A point that leaves the region downstream is released (a free fluid
// point from then on). The injected volume is s A, s the distance travelled and A the
// buffer's cross-section (points in one slab x cell volume / P). A volume-rate source
// (inflow `rate` Q) sets the speed to Q / A, so that s A = Q t. A pressure-controlled source
// (inflow `pressure` p_r) is a reservoir at p_r behind the buffer: each step the piston's
// speed relaxes towards (p_r - p_buffer) / (rho0 c0), the speed at which a piston raises
// the fluid it meets from p_buffer to p_r (the water-hammer relation; as a boundary, the
// incoming characteristic of a reservoir that absorbs what comes back), so it slows as what
// it fills comes up to p_r, and retreats (down to its start, no further) above p_r.
#include <optional>
#include <string>
#include <vector>

#include "perifrac/fluid/fluid_setup.hpp"
#include "perifrac/fluid/fluid_store.hpp"

namespace perifrac {

template <int D>
class FluidInflow {
 public:
  struct Inlet {
    std::string name;    // the fluid's name (series columns)
    int fluid = 0;       // index into FluidSetup::fluids
    RegionPtr region;
    Vec<D> velocity = Vec<D>::Zero();
    Vec<D> direction = Vec<D>::Zero();  // unit vector along the velocity
    double speed = 0;
    double period = 0;                  // P: lattice period along the direction [m]
    std::vector<Vec<D>> slab;           // the initial upstream slab (template of new points)
    double travelled = 0;               // s [m]
    long slabs_created = 0;
    long points_created = 0;
    double area = 0;                    // A = slab points x cell volume / P [m^2] (2D: x thickness)
    std::optional<double> reservoir_pressure;  // p_r of a pressure-controlled source [Pa above p_b]
    double ramp_time = 0;               // p_r rises linearly over this time [s]
    double elapsed = 0;                 // time since the run started [s]
    double buffer_pressure = 0;         // p at the buffer's downstream slab [Pa above p_b]
  };

  // Prescribes the points of each fluid with an inflow that lie in its region and takes
  // the buffer's upstream slab as the template. Throws InputError (pointing at the inflow)
  // if the region holds no point of its fluid, is thinner than the horizon along the
  // velocity (the first free point would lack a full family of buffer points), or the
  // velocity is not along a lattice direction (no period P to repeat the slab by).
  void setup(const FluidSetup& setup, const FluidMaterial& material, FluidPoints<D>& points,
             const std::vector<int>& fluid_of_point, double cell_volume);
  bool empty() const { return inlets_.empty(); }
  // After the drift of a step of dt (velocities kicked by the fluid force, positions
  // drifted with them): puts the prescribed points where the inflow velocity takes them,
  // updates which points are prescribed, and appends the new slabs (fluid_of_point is
  // extended). Returns the number of points appended.
  std::size_t apply(FluidPoints<D>& points, std::vector<int>& fluid_of_point, double dt);
  // Instead of apply() while the inflows wait (a drained in-situ phase): the prescribed
  // points stay where they were before this step's drift, at rest; nothing travels.
  void hold(FluidPoints<D>& points, double dt);

  // The reservoir's pressure now (ramped); 0 for a piston or a rate source.
  static double reservoir_now(const Inlet& inlet);
  // Series columns per inlet: NAME_inflow_volume [m^3], NAME_inflow_rate [m^3/s],
  // NAME_inflow_points (created so far), NAME_volume (sum V of the fluid's points),
  // NAME_inflow_pressure (at the buffer's downstream slab, above p_b [Pa]).
  std::vector<std::string> columns() const;
  void values(const FluidPoints<D>& points, const std::vector<int>& fluid_of_point,
              std::vector<double>& row) const;
  const std::vector<Inlet>& inlets() const { return inlets_; }

  // Checkpoints, f(name, value): which point each inlet prescribes and its counters (the
  // inlets themselves follow from the case).
  template <typename F>
  void for_each_state(F&& f) {
    f("owner", owner_);
    for (std::size_t k = 0; k < inlets_.size(); ++k) {
      const std::string inlet = "inlet_" + std::to_string(k) + "/";
      f(inlet + "travelled", inlets_[k].travelled);
      f(inlet + "slabs_created", inlets_[k].slabs_created);
      f(inlet + "points_created", inlets_[k].points_created);
      f(inlet + "speed", inlets_[k].speed);  // a pressure-controlled piston's speed varies
      f(inlet + "elapsed", inlets_[k].elapsed);
      f(inlet + "buffer_pressure", inlets_[k].buffer_pressure);
    }
  }

 private:
  std::vector<Inlet> inlets_;
  std::vector<int> owner_;  // per fluid point: the inlet that prescribes it, -1 none
  double cell_volume_ = 0;
  FluidMaterial material_;  // the equation of state of the buffer pressure
  double relaxation_time_ = 0;  // a pressure-controlled speed relaxes over one horizon's transit [s]
};

}  // namespace perifrac
