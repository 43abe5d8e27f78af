#include "perifrac/fluid/fluid_system.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "perifrac/core/error.hpp"
#include "perifrac/fluid/equation_of_state.hpp"
#include "perifrac/fluid/fluid_diffusion.hpp"
#include "perifrac/fluid/fluid_fused_passes.hpp"
#include "perifrac/fluid/fluid_kinematics.hpp"
#include "perifrac/geometry/lattice.hpp"

namespace perifrac {

namespace {

bool same_material(const FluidSpec& a, const FluidSpec& b) {
  return a.rho0 == b.rho0 && a.sound_speed == b.sound_speed && a.tait_exponent == b.tait_exponent &&
         a.background_pressure == b.background_pressure && a.viscosity == b.viscosity &&
         a.shifting == b.shifting && a.v_max == b.v_max &&
         a.linear_viscosity == b.linear_viscosity &&
         a.quadratic_viscosity == b.quadratic_viscosity && a.repulsion == b.repulsion &&
         a.density_reinit_every == b.density_reinit_every &&
         a.density_diffusion == b.density_diffusion;
}

}  // namespace

FluidMaterial fluid_material(const FluidSpec& f, double horizon_factor) {
  FluidMaterial m;
  m.rho0 = f.rho0;
  m.c0 = f.sound_speed;
  m.n = f.tait_exponent;
  m.p_b = f.background_pressure;
  m.clamp = PressureClamp::surface;  // NOTES §3: no tension at the free surface
  m.mu = f.viscosity;
  m.C_l = f.linear_viscosity;
  m.C_q = f.quadratic_viscosity;
  m.C_PST = f.shifting;
  m.v_max = f.v_max;
  m.C_RF = f.repulsion;
  m.reinit_interval = static_cast<int>(f.density_reinit_every);
  m.surface_density_floor = f.surface_density_floor;
  m.density_diffusion = f.density_diffusion;
  m.horizon_factor = horizon_factor;
  return m;
}

template <int D>
FluidSystem<D>::FluidSystem(const FluidSetup& setup, std::int64_t id_offset)
    : dx_(setup.spacing), list_(setup.horizon() * (1.0 + 1e-9), 0.3 * setup.spacing) {
  if (setup.fluids.empty()) return;
  for (std::size_t k = 1; k < setup.fluids.size(); ++k)
    if (!same_material(setup.fluids[0], setup.fluids[k])) {
      const SourceRef& s = setup.fluids[k].source;
      throw InputError(setup.file, s.line, s.column, s.key,
                       "fluids with different parameters are not supported yet: every fluid must "
                       "have the same rho0, sound_speed, ... as the first");
    }
  material_ = fluid_material(setup.fluids[0], setup.horizon_factor);
  gravity_ = from3<D>(setup.gravity);
  const double cell_volume = D == 3 ? std::pow(dx_, 3) : dx_ * dx_ * setup.thickness;
  ref_ = fluid_reference<D>(material_, dx_, cell_volume);
  influence_ = make_fluid_influence(material_, dx_);
  list_ = FluidVerletList<D>(setup.horizon() * (1.0 + 1e-9), 0.3 * dx_, influence_.inv_width2);

  LatticeSpec lattice;
  lattice.dimension = D;
  lattice.spacing = dx_;
  lattice.angle_rad = setup.lattice_angle_deg * std::numbers::pi / 180.0;
  lattice.origin = setup.lattice_origin;
  const double g = gravity_.norm();
  const Vec<D> up = g > 0 ? Vec<D>(-gravity_ / g) : Vec<D>::Zero();
  for (std::size_t f = 0; f < setup.fluids.size(); ++f) {
    const FluidSpec& fluid = setup.fluids[f];
    names_.push_back(fluid.name);
    if (!fluid.region) continue;  // flows only in the cracks (coupling/crack_flow_coupling)
    std::vector<Vec3> filled;
    try {
      filled = fill_region(*fluid.region, lattice);
    } catch (const std::invalid_argument& e) {
      throw InputError(setup.file, fluid.source.line, fluid.source.column,
                       fluid.source.key + ".region", e.what());
    }
    if (filled.empty())
      throw InputError(setup.file, fluid.source.line, fluid.source.column,
                       fluid.source.key + ".region",
                       "fluid '" + fluid.name + "' holds no lattice point (region smaller than the spacing?)");
    // H: the top of the region along -g (its bounding box's highest corner).
    double top = -std::numeric_limits<double>::infinity();
    Vec3 lower, upper;
    if (fluid.region->bounds(lower, upper, D)) {
      for (int corner = 0; corner < (1 << D); ++corner) {
        Vec<D> c;
        for (int d = 0; d < D; ++d) c[d] = (corner >> d) & 1 ? upper[d] : lower[d];
        top = std::max(top, up.dot(c));
      }
    }
    for (const Vec3& node : filled) {
      const std::size_t i = points_.size();
      points_.resize(i + 1);
      points_.global_id[i] = id_offset + static_cast<std::int64_t>(i);
      points_.position[i] = from3<D>(node);
      double p = material_.p_b;
      if (fluid.hydrostatic_initial && g > 0) p += fluid.rho0 * g * (top - up.dot(points_.position[i]));
      if (fluid.hold_pressure) {
        p += *fluid.hold_pressure;
        points_.flags[i] |= kFluidHeld | kFluidNoShift;
      }
      points_.density[i] = tait_density(material_, p);
      points_.mass[i] = points_.density[i] * cell_volume;
      fluid_of_point_.push_back(static_cast<int>(f));
    }
  }
  points_.update_volumes();
  initial_position_ = points_.position;
  initial_density_ = points_.density;
  fields_.resize(points_.size());
  inflow_.setup(setup, material_, points_, fluid_of_point_, cell_volume);  // injection (fluid_inflow.hpp)
}

template <int D>
void FluidSystem<D>::shape_gradient_and_viscosity_rates() {
  // The first of two fused sweeps over the families (fluid/fluid_fused_passes.hpp).
  accumulate_shape_gradient_and_viscosity_rates(points_, list_.family(), list_.weights(), material_,
                                                fields_);
}

// A distributed run: the rows of every rank's block (its families' sums and its walls'),
// gathered before the first read at a partner or of the whole.
template <int D>
void FluidSystem<D>::finalize_shape() {
  const RowShare& share = list_.share();
  if (share.divided()) {
    share.gather(fields_.shape);
    share.gather(fields_.support_grad);
    share.gather(fields_.support);
    if (has_artificial_viscosity(material_)) share.gather(fields_.av_phi);
  }
  finalize_shape_tensors(points_, material_, ref_, fields_);
}

template <int D>
void FluidSystem<D>::finalize_velocity_gradient(bool density_gradient) {
  list_.share().gather(fields_.grad_v);
  if (density_gradient) list_.share().gather(fields_.grad_rho);
  perifrac::finalize_velocity_gradient(points_, fields_, density_gradient);
}

template <int D>
void FluidSystem<D>::stress_and_viscosity_factors() {
  compute_stress(points_, material_, fields_);
  finalize_viscosity_factors(points_, material_, material_.horizon(dx_), fields_);
}

template <int D>
void FluidSystem<D>::momentum_and_viscosity() {
  compute_momentum_and_viscosity(points_, list_.family(), list_.weights(), material_, gravity_, fields_);
}

template <int D>
void FluidSystem<D>::kick(double dt) {
  const long n = static_cast<long>(points_.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i)
    if (!(points_.flags[i] & kFluidHeld)) points_.velocity[i] += (dt / points_.density[i]) * fields_.force[i];
}

template <int D>
void FluidSystem<D>::continuity_gradient(bool density_gradient) {
  // Families of y^n: the drift comes after (symplectic order, NOTES §3).
  accumulate_velocity_gradient(points_, list_.family(), list_.weights(), fields_, density_gradient);
}

template <int D>
void FluidSystem<D>::density_diffusion() {
  add_density_diffusion(points_, list_.family(), list_.weights(), material_, ref_, dx_, fields_);
  if (material_.density_diffusion > 0) list_.share().gather(fields_.density_rate);
}

template <int D>
void FluidSystem<D>::drift(double dt) {
  const long n = static_cast<long>(points_.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (points_.flags[i] & kFluidHeld) continue;  // held: density and position fixed
    points_.density[i] += dt * fields_.density_rate[i];
    points_.position[i] += dt * points_.velocity[i];
  }
}

template <int D>
void FluidSystem<D>::surface_density_floor() {
  if (material_.surface_density_floor) {
    // The free surface is at p = 0: a density below rho(p = 0) on a surface point comes
    // from the truncated continuity sum (no tension to restore it), not from physics.
    const long n = static_cast<long>(points_.size());
    const double rho_free = tait_density(material_, 0.0);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
      if ((points_.flags[i] & kFluidSurface) && points_.density[i] < rho_free)
        points_.density[i] = rho_free;
  }
}

template <int D>
void FluidSystem<D>::apply_inflow(double dt) {
  if (inflow_.empty() || inflow_.apply(points_, fluid_of_point_, dt) == 0) return;
  for (std::size_t i = initial_position_.size(); i < points_.size(); ++i)
    initial_position_.push_back(points_.position[i]);
  fields_.resize(points_.size());
  list_.invalidate();  // the candidate lists do not know the new points
}

template <int D>
void FluidSystem<D>::drain(double dt) {
  inflow_.hold(points_, dt);
  const long n = static_cast<long>(std::min(points_.size(), initial_density_.size()));
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) points_.density[i] = initial_density_[i];
  points_.update_volumes();
}

// A prescribed point's velocity is the inflow's: the force the fluid puts on it must not
// kick it, or the continuity (computed with the kicked velocity, before apply_inflow puts
// it back) would see a piston that recoils from the fluid it pushes; the tube then failed
// to compress (0.06 % density rise where the piston had swept 1.8 % of the volume).
template <int D>
void FluidSystem<D>::finish_forces() {
  list_.share().gather(fields_.force);  // every rank's block (its families' and walls' sums)
  if (inflow_.empty()) return;
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (points_.flags[i] & kFluidPrescribed) fields_.force[i] = Vec<D>::Zero();
}

template <int D>
void FluidSystem<D>::check(long step, double time, double dt) const {
  if (empty()) return;
  const long n = static_cast<long>(points_.size());
  const double limit = dx_ / dt;
  long bad = -1;
  int cause = 0;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const double v2 = points_.velocity[i].squaredNorm();
    const double ratio = points_.density[i] / material_.rho0;
    int c = 0;
    if (!std::isfinite(v2) || !std::isfinite(points_.position[i].squaredNorm()) ||
        !std::isfinite(ratio))
      c = 1;
    else if (v2 > limit * limit)
      c = 2;
    else if (ratio < 0.5 || ratio > 2.0)
      c = 3;
    if (c) {
#pragma omp critical
      if (bad < 0 || i < bad) {
        bad = i;
        cause = c;
      }
    }
  }
  if (bad < 0) return;
  std::string at;
  for (int d = 0; d < D; ++d) at += fmt::format("{}{:.6g}", d ? ", " : "", points_.position[bad][d]);
  const std::string what =
      cause == 1   ? std::string("fluid position, velocity or density is not finite")
      : cause == 2 ? std::string("fluid point moved more than one spacing in a step")
                   : fmt::format("fluid density ratio rho/rho0 = {:.4g} outside [0.5, 2]",
                                 points_.density[bad] / material_.rho0);
  throw NumericalError(step, time, static_cast<long>(points_.global_id[bad]),
                       fmt::format("{} (fluid point id {}, fluid '{}', at [{}])", what,
                                   points_.global_id[bad], fluid_name(static_cast<Index>(bad)), at));
}

template <int D>
FluidReport FluidSystem<D>::report() const {
  FluidReport r;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    r.mass += points_.mass[i];
    r.kinetic += 0.5 * points_.mass[i] * points_.velocity[i].squaredNorm();
    r.potential -= points_.mass[i] * gravity_.dot(points_.position[i] - initial_position_[i]);
  }
  return r;
}

template <int D>
FieldRegistry FluidSystem<D>::output_fields() const {
  FieldRegistry registry;
  const auto& p = points_;
  registry.add({"pressure", 1, [&p](long i, double* out) { out[0] = p.pressure[i]; }});
  registry.add({"density", 1, [&p](long i, double* out) { out[0] = p.density[i]; }});
  registry.add({"velocity", 3, [&p](long i, double* out) {
                  for (int d = 0; d < 3; ++d) out[d] = d < D ? p.velocity[i][d] : 0.0;
                }});
  registry.add({"volume", 1, [&p](long i, double* out) { out[0] = p.volume[i]; }});
  registry.add({"surface", 1, [&p](long i, double* out) { out[0] = (p.flags[i] & kFluidSurface) ? 1 : 0; },
                true});
  registry.add({"id", 1, [&p](long i, double* out) { out[0] = static_cast<double>(p.global_id[i]); },
                true});
  return registry;
}

template class FluidSystem<2>;
template class FluidSystem<3>;

}  // namespace perifrac
