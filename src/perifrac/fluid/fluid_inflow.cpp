#include "perifrac/fluid/fluid_inflow.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "perifrac/core/error.hpp"
#include "perifrac/fluid/equation_of_state.hpp"

namespace perifrac {

namespace {

// The shortest lattice translation along `n` (the fluid's lattice: spacing, 2D
// rotation): a slab of that thickness repeats exactly, so copies of it continue the
// buffer's lattice without gaps or overlaps. 0 if no translation within 8 spacings is
// parallel to n (a direction off the lattice).
template <int D>
double lattice_period(const FluidSetup& setup, const Vec<D>& n) {
  Mat<D> basis = setup.spacing * Mat<D>::Identity();  // columns: lattice vectors
  if constexpr (D == 2) {
    const double a = setup.lattice_angle_deg * std::numbers::pi / 180.0;
    basis << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    basis *= setup.spacing;
  }
  double best = 0;
  const int r = 8;
  Vec<D> c = Vec<D>::Constant(-r);
  for (;;) {
    const Vec<D> t = basis * c;
    const double along = t.dot(n);
    if (along > 1e-9 * setup.spacing && (t - along * n).norm() < 1e-6 * setup.spacing &&
        (best == 0 || along < best))
      best = along;
    int d = 0;
    while (d < D && c[d] == r) c[d++] = -r;
    if (d == D) break;
    c[d] += 1;
  }
  return best;
}

}  // namespace

template <int D>
void FluidInflow<D>::setup(const FluidSetup& setup, const FluidMaterial& material,
                           FluidPoints<D>& points, const std::vector<int>& fluid_of_point,
                           double cell_volume) {
  cell_volume_ = cell_volume;
  material_ = material;
  // The buffer pressure the controller reads answers a change of the piston's speed once the
  // wave it sends has crossed a horizon; relaxing the speed over that time keeps the loop
  // from chasing its own delay.
  relaxation_time_ = setup.horizon() / material.c0;
  owner_.assign(points.size(), -1);
  for (std::size_t f = 0; f < setup.fluids.size(); ++f) {
    if (!setup.fluids[f].inflow) continue;
    const InflowSpec& in = *setup.fluids[f].inflow;
    auto fail = [&](const std::string& what) {
      throw InputError(setup.file, in.source.line, in.source.column, in.source.key, what);
    };
    Inlet inlet;
    inlet.name = setup.fluids[f].name;
    inlet.fluid = static_cast<int>(f);
    inlet.region = in.region;
    inlet.velocity = from3<D>(in.velocity);
    inlet.speed = inlet.velocity.norm();
    inlet.direction = inlet.velocity / inlet.speed;
    inlet.period = lattice_period<D>(setup, inlet.direction);
    if (inlet.period <= 0)
      fail("inflow velocity is not along a lattice direction (new rows could not continue the "
           "fluid's lattice): give it along a lattice vector of at most 8 spacings per "
           "component, such as an axis or a diagonal");
    const int k = static_cast<int>(inlets_.size());
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    std::vector<Index> mine;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (fluid_of_point[i] == static_cast<int>(f) && in.region->contains(to3<D>(points.position[i]), D)) {
        mine.push_back(static_cast<Index>(i));
        const double s = inlet.direction.dot(points.position[i]);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
    if (mine.empty())
      fail(fmt::format("inflow region of fluid '{}' holds none of its points (put it inside the "
                       "fluid's region, at the upstream end of the tube)", inlet.name));
    if (hi - lo + inlet.period < setup.horizon() * (1 - 1e-9))
      fail(fmt::format("inflow buffer of fluid '{}' is {:.4g} m thick along the velocity, less than "
                       "the horizon {:.4g} m: the first free point downstream would see a truncated "
                       "buffer", inlet.name, hi - lo + inlet.period, setup.horizon()));
    for (const Index i : mine)
      if (inlet.direction.dot(points.position[i]) < lo + inlet.period * (1 - 1e-9))
        inlet.slab.push_back(points.position[i]);
    inlet.area = static_cast<double>(inlet.slab.size()) * cell_volume / inlet.period;
    // A volume-rate source: the piston's speed is what sweeps Q through the buffer's
    // cross-section, so that the injected volume s A is Q t.
    if (in.rate) {
      inlet.speed = *in.rate / inlet.area;
      inlet.velocity = inlet.speed * inlet.direction;
    }
    // A pressure-controlled source starts at rest; apply() sets its speed from the buffer.
    if (in.pressure) {
      inlet.reservoir_pressure = in.pressure;
      inlet.ramp_time = in.ramp_time;
      inlet.speed = 0;
      inlet.velocity = Vec<D>::Zero();
    }
    for (const Index i : mine) {
      owner_[i] = k;
      points.flags[i] |= kFluidPrescribed;
      points.velocity[i] = inlet.velocity;
    }
    inlets_.push_back(std::move(inlet));
  }
}

template <int D>
std::size_t FluidInflow<D>::apply(FluidPoints<D>& points, std::vector<int>& fluid_of_point,
                                  double dt) {
  const std::size_t before = points.size();
  owner_.resize(before, -1);
  // The drift used the kicked velocity v; a prescribed point moves with v_in instead.
  for (std::size_t i = 0; i < before; ++i)
    if (owner_[i] >= 0) {
      const Vec<D>& v_in = inlets_[owner_[i]].velocity;
      points.position[i] += dt * (v_in - points.velocity[i]);
      points.velocity[i] = v_in;
    }
  for (std::size_t k = 0; k < inlets_.size(); ++k) {
    Inlet& inlet = inlets_[k];
    inlet.travelled += inlet.speed * dt;
    inlet.elapsed += dt;
    // Which points are prescribed now (released downstream, or caught by backflow).
    double exit_s = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < before; ++i) {
      if (fluid_of_point[i] != inlet.fluid) continue;
      const bool inside = inlet.region->contains(to3<D>(points.position[i]), D);
      if (inside) {
        owner_[i] = static_cast<int>(k);
        points.flags[i] |= kFluidPrescribed;
        points.velocity[i] = inlet.velocity;
        exit_s = std::max(exit_s, inlet.direction.dot(points.position[i]));
      } else if (owner_[i] == static_cast<int>(k)) {
        owner_[i] = -1;
        points.flags[i] &= static_cast<std::uint8_t>(~kFluidPrescribed);
      }
    }
    // New points take the density of the buffer's downstream slab, which the continuity
    // has brought to the tube's state; so they enter at the tube's pressure rather than
    // at rho0 (at c0 = 1500 m/s and 10 MPa the difference is 0.4 %, more at a lower c0).
    double rho_sum = 0;
    long rho_count = 0;
    for (std::size_t i = 0; i < before; ++i)
      if (owner_[i] == static_cast<int>(k) &&
          inlet.direction.dot(points.position[i]) > exit_s - inlet.period * (1 - 1e-9)) {
        rho_sum += points.density[i];
        ++rho_count;
      }
    const double rho_new = rho_count > 0 ? rho_sum / static_cast<double>(rho_count) : 0.0;
    if (rho_count > 0) inlet.buffer_pressure = tait_pressure(material_, rho_new) - material_.p_b;
    // The rest of the buffer takes that state too: it is a piston of the tube's fluid. Left
    // to the continuity, its upstream rows (a free surface moving along the walls) gathered
    // density from the walls alone, up to 200 MPa at their corners in a 3D borehole whose
    // downstream slab stood at 5 MPa, and loaded the walls with it.
    for (std::size_t i = 0; rho_count > 0 && i < before; ++i)
      if (owner_[i] == static_cast<int>(k) &&
          inlet.direction.dot(points.position[i]) <= exit_s - inlet.period * (1 - 1e-9)) {
        points.density[i] = rho_new;
        points.volume[i] = points.mass[i] / rho_new;
      }
    if (inlet.reservoir_pressure) {
      // The speed that lifts the fluid at the buffer's face to p_r, relaxed over the
      // controller's delay. Above p_r the reservoir takes fluid back (the piston retreats:
      // the overshoot of the filling wave is absorbed, not trapped), but never more than it
      // gave: the buffer does not retreat behind where it started.
      double wanted = (reservoir_now(inlet) - inlet.buffer_pressure) /
                      (material_.rho0 * material_.c0);
      if (inlet.travelled <= 0) wanted = std::max(wanted, 0.0);
      const double relax = std::min(1.0, dt / relaxation_time_);
      inlet.speed += relax * (wanted - inlet.speed);
      if (inlet.travelled <= 0) inlet.speed = std::max(inlet.speed, 0.0);
      inlet.velocity = inlet.speed * inlet.direction;
      for (std::size_t i = 0; i < before; ++i)
        if (owner_[i] == static_cast<int>(k)) points.velocity[i] = inlet.velocity;
    }
    while (rho_count > 0 && inlet.travelled >= static_cast<double>(inlet.slabs_created + 1) * inlet.period) {
      ++inlet.slabs_created;
      const double offset = inlet.travelled - static_cast<double>(inlet.slabs_created) * inlet.period;
      for (const Vec<D>& y0 : inlet.slab) {
        const std::size_t i = points.size();
        points.resize(i + 1);
        points.global_id[i] = points.global_id[i - 1] + 1;  // fluid ids are consecutive
        points.flags[i] = kFluidPrescribed;
        points.position[i] = y0 + offset * inlet.direction;
        points.velocity[i] = inlet.velocity;
        points.density[i] = rho_new;
        points.mass[i] = rho_new * cell_volume_;
        points.volume[i] = cell_volume_;
        fluid_of_point.push_back(inlet.fluid);
        owner_.push_back(static_cast<int>(k));
        ++inlet.points_created;
      }
    }
  }
  return points.size() - before;
}

template <int D>
void FluidInflow<D>::hold(FluidPoints<D>& points, double dt) {
  for (std::size_t i = 0; i < points.size() && i < owner_.size(); ++i)
    if (owner_[i] >= 0) {
      points.position[i] -= dt * points.velocity[i];
      points.velocity[i] = Vec<D>::Zero();
    }
}

template <int D>
double FluidInflow<D>::reservoir_now(const Inlet& inlet) {
  if (!inlet.reservoir_pressure) return 0;
  const double ramp = inlet.ramp_time > 0 ? std::min(1.0, inlet.elapsed / inlet.ramp_time) : 1.0;
  return ramp * *inlet.reservoir_pressure;
}

template <int D>
std::vector<std::string> FluidInflow<D>::columns() const {
  std::vector<std::string> out;
  for (const Inlet& inlet : inlets_)
    for (const char* c : {"inflow_volume", "inflow_rate", "inflow_points", "volume", "inflow_pressure"})
      out.push_back(inlet.name + "_" + c);
  return out;
}

template <int D>
void FluidInflow<D>::values(const FluidPoints<D>& points, const std::vector<int>& fluid_of_point,
                            std::vector<double>& row) const {
  for (const Inlet& inlet : inlets_) {
    const double area = inlet.area;
    double volume = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (fluid_of_point[i] == inlet.fluid) volume += points.volume[i];
    row.insert(row.end(), {inlet.travelled * area, inlet.speed * area,
                           static_cast<double>(inlet.points_created), volume, inlet.buffer_pressure});
  }
}

template class FluidInflow<2>;
template class FluidInflow<3>;

}  // namespace perifrac
