#include "perifrac/coupling/fluid_solid_step.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "perifrac/core/error.hpp"
#include "perifrac/core/resize_with_slack.hpp"
#include "perifrac/fluid/equation_of_state.hpp"
#include "perifrac/fluid/fluid_diffusion.hpp"
#include "perifrac/fluid/fluid_filters.hpp"
#include "perifrac/fluid/fluid_fused_passes.hpp"
#include "perifrac/fluid/fluid_forces.hpp"
#include "perifrac/fluid/fluid_kinematics.hpp"
#include "perifrac/fluid/fluid_timestep.hpp"
#include "perifrac/geometry/lattice.hpp"
#include "perifrac/neighbors/cell_grid.hpp"
#include "perifrac/neighbors/csr_transpose.hpp"

namespace perifrac {

namespace {

FluidMaterial material_of(const FluidSpec& f, double horizon_factor) {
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

bool same_material(const FluidSpec& a, const FluidSpec& b) {
  return a.rho0 == b.rho0 && a.sound_speed == b.sound_speed && a.tait_exponent == b.tait_exponent &&
         a.background_pressure == b.background_pressure && a.viscosity == b.viscosity &&
         a.shifting == b.shifting && a.v_max == b.v_max &&
         a.linear_viscosity == b.linear_viscosity &&
         a.quadratic_viscosity == b.quadratic_viscosity && a.repulsion == b.repulsion &&
         a.density_reinit_every == b.density_reinit_every &&
         a.density_diffusion == b.density_diffusion;
}

// Share of a solid point that acts as a wall (Eq. 32): 1 - damage; rigid points are intact.
template <int D>
double intact(const PointStore<D>& solid, Index w) {
  return (solid.flags[w] & kRigid) ? 1.0 : std::max(0.0, 1.0 - solid.damage[w]);
}

}  // namespace

template <int D>
FluidSolidStep<D>::FluidSolidStep(const CaseSpec& spec, std::int64_t id_offset)
    : spec_(spec),
      dx_(spec.spacing),
      list_(spec.horizon() * (1.0 + 1e-9), 0.3 * spec.spacing),
      walls_(spec.horizon() * (1.0 + 1e-9), 0.3 * spec.spacing) {
  if (spec.fluids.empty()) return;
  for (std::size_t k = 1; k < spec.fluids.size(); ++k)
    if (!same_material(spec.fluids[0], spec.fluids[k])) {
      const SourceRef& s = spec.fluids[k].source;
      throw InputError(spec.file, s.line, s.column, s.key,
                       "fluids with different parameters are not supported yet: every fluid must "
                       "have the same rho0, sound_speed, ... as the first");
    }
  material_ = material_of(spec.fluids[0], spec.horizon_factor);
  adami_ = spec.coupling.wall_model == CouplingSpec::WallModel::adami;
  free_slip_ = spec.coupling.free_slip;
  gravity_ = from3<D>(spec.gravity);
  const double cell_volume = D == 3 ? std::pow(dx_, 3) : dx_ * dx_ * spec.thickness;
  ref_ = fluid_reference<D>(material_, dx_, cell_volume);
  influence_ = make_fluid_influence(material_, dx_);
  list_ = FluidVerletList<D>(spec.horizon() * (1.0 + 1e-9), 0.3 * dx_, influence_.inv_width2);
  walls_ = WallVerletList<D>(influence_.horizon, 0.3 * dx_, influence_.inv_width2,
                             spec.coupling.mirror_walls ? 0.5 * dx_ : 0.0);

  LatticeSpec lattice;
  lattice.dimension = D;
  lattice.spacing = dx_;
  lattice.angle_rad = spec.lattice_angle_deg * std::numbers::pi / 180.0;
  lattice.origin = spec.lattice_origin;
  const double g = gravity_.norm();
  const Vec<D> up = g > 0 ? Vec<D>(-gravity_ / g) : Vec<D>::Zero();
  for (std::size_t f = 0; f < spec.fluids.size(); ++f) {
    const FluidSpec& fluid = spec.fluids[f];
    std::vector<Vec3> filled;
    try {
      filled = fill_region(*fluid.region, lattice);
    } catch (const std::invalid_argument& e) {
      throw InputError(spec.file, fluid.source.line, fluid.source.column,
                       fluid.source.key + ".region", e.what());
    }
    if (filled.empty())
      throw InputError(spec.file, fluid.source.line, fluid.source.column,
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
        has_held_ = true;
      }
      points_.density[i] = tait_density(material_, p);
      points_.mass[i] = points_.density[i] * cell_volume;
      fluid_of_point_.push_back(static_cast<int>(f));
    }
  }
  points_.update_volumes();
  initial_position_ = points_.position;
  fields_.resize(points_.size());
  inflow_.setup(spec, points_, fluid_of_point_, cell_volume);  // injection (fluid_inflow.hpp)
}

template <int D>
double FluidSolidStep<D>::time_step() const {
  return fluid_time_step(material_, dx_, material_.v_max, gravity_.norm());
}

template <int D>
void FluidSolidStep<D>::set_mirror_roots(const std::vector<std::pair<Index, Index>>& roots) {
  root_of_.clear();
  for (const auto& [image, root] : roots) {
    if (root_of_.size() <= static_cast<std::size_t>(image)) root_of_.resize(image + 1, -1);
    root_of_[image] = root;
  }
  walls_.invalidate();
}

template <int D>
double FluidSolidStep<D>::wall_intact(const PointStore<D>& solid, Index w) const {
  if (static_cast<std::size_t>(w) >= solid_count_ && static_cast<std::size_t>(w) < root_of_.size() &&
      root_of_[w] >= 0)
    return intact(solid, root_of_[w]);
  return intact(solid, w);
}

template <int D>
void FluidSolidStep<D>::build_wall_families(const PointStore<D>& solid, std::size_t solid_count) {
  solid_count_ = solid_count;
  // With coupling.mirror_walls the images that stand for solid are walls too (the wall
  // list decides which at each rebuild). A symmetry plane mirrors the solid; the fluid on
  // the far side is the user's (a fluid region that reaches across the plane, as the
  // Sneddon case's x = 0 share). An image with fluid on it is where the mirrored fluid is,
  // not solid; every other image is the mirrored solid, and without it the fluid next to
  // the plane had a truncated M that pushed the face harder (Sneddon: 1.8 % at x = 0.1 l).
  const FluidFamily& walls = walls_.update(points_.position, solid.position, solid_count);
  const long n = static_cast<long>(points_.size());
  const std::size_t bonds = walls.bonds();
  resize_with_slack(wall_weight_, bonds);
  resize_with_slack(wall_pair_force_, bonds);
  std::fill(wall_pair_force_.begin(), wall_pair_force_.end(), Vec<D>::Zero());
  const std::int64_t* offset = walls.offset.data();
  const Index* partner = walls.partner.data();
  const double* omega = walls_.weights().data();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i)
    for (std::int64_t k = offset[i]; k < offset[i + 1]; ++k) {
      const Index w = partner[k];
      wall_weight_[k] = omega[k] * wall_intact(solid, w) * solid.volume[w];
    }
  // Per solid point: its wall bonds in ascending fluid index, so that wall_pressures and
  // the reaction gather (no races) and add in the order of the serial scatter they replace.
  transpose_csr(walls.offset, walls.partner, solid.size(), wall_t_);
}

// Adami et al. (2012): p_w = sum_f [p_f + rho_f (g - a_w).(y_w - y_f)] W / sum W,
// clamped >= 0, rho_w = rho(p_w); and vbar_w = sum v_f W / sum W.
// A gather per solid point over its transposed wall family (ascending fluid index).
template <int D>
void FluidSolidStep<D>::wall_pressures(const PointStore<D>& solid) {
  const std::size_t ns = solid.size();
  wall_p_.assign(ns, 0.0);
  wall_den_.assign(ns, 0.0);
  wall_rho_.assign(ns, material_.rho0);
  wall_vbar_.assign(ns, Vec<D>::Zero());
  const bool static_solve = spec_.time.solver == SolverKind::static_relaxation;
  const long nw = wall_t_.offset.empty() ? 0 : static_cast<long>(std::min(ns, wall_t_.offset.size() - 1));
  const double* wall_omega = walls_.weights().data();  // omega(|Y|) per wall bond, raw
#pragma omp parallel for schedule(static)
  for (long w = 0; w < nw; ++w) {
    const std::int64_t begin = wall_t_.offset[w], end = wall_t_.offset[w + 1];
    if (begin == end) continue;
    // A static solve's force is a residual of the fictitious relaxation, not an
    // acceleration: walls count as at rest there.
    const bool at_rest = (solid.flags[w] & kRigid) || static_solve;
    const Vec<D> a_w = at_rest ? Vec<D>::Zero() : Vec<D>(solid.force[w] / solid.density[w]);
    double p = 0, den = 0;
    Vec<D> vbar = Vec<D>::Zero();
    for (std::int64_t s = begin; s < end; ++s) {
      const Index i = wall_t_.row[s];
      const double W = wall_omega[wall_t_.entry[s]];
      p += W * (points_.pressure[i] +
                points_.density[i] * (gravity_ - a_w).dot(solid.position[w] - points_.position[i]));
      den += W;
      vbar += W * points_.velocity[i];
    }
    wall_p_[w] = p;
    wall_den_[w] = den;
    wall_vbar_[w] = vbar;
    if (den <= 0) continue;
    wall_p_[w] = std::max(0.0, p / den);
    wall_vbar_[w] /= den;
    wall_rho_[w] = tait_density(material_, wall_p_[w]);
  }
}

template <int D>
void FluidSolidStep<D>::shepard_with_walls(const PointStore<D>& solid) {
  (void)solid;
  const long n = static_cast<long>(points_.size());
  const FluidFamily& fam = list_.family();
  const std::vector<double>& omega = list_.weights();
  std::vector<double> filtered(points_.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (points_.flags[i] & (kFluidSurface | kFluidHeld)) {  // truncated sum / held density
      filtered[i] = points_.density[i];
      continue;
    }
    double sm = points_.mass[i], sv = points_.volume[i];
    for (std::int64_t k = fam.offset[i]; k < fam.offset[i + 1]; ++k) {
      const Index j = fam.partner[k];
      sm += omega[k] * points_.mass[j];
      sv += omega[k] * points_.volume[j];
    }
    for (std::int64_t k = wall_offset()[i]; k < wall_offset()[i + 1]; ++k) {
      sm += wall_weight_[k] * wall_rho_[wall_partner()[k]];
      sv += wall_weight_[k];
    }
    filtered[i] = sm / sv;
  }
  points_.density.swap(filtered);
  points_.update_volumes();
}

template <int D>
void FluidSolidStep<D>::add_wall_shape(const PointStore<D>& solid) {
  const long n = static_cast<long>(points_.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i)
    for (std::int64_t k = wall_offset()[i]; k < wall_offset()[i + 1]; ++k) {
      const Vec<D> Y = solid.position[wall_partner()[k]] - points_.position[i];
      const double wv = wall_weight_[k];
      fields_.shape[i].noalias() += (wv * Y) * Y.transpose();
      fields_.support_grad[i] += wv * Y;
      fields_.support[i] += wv;
    }
}

// Wall velocity in L (Eq. 17 with fictitious neighbours): no slip uses the solid
// point's velocity (paper) or Adami's v_w = 2 v_wall - vbar for the part across the
// bond (the part along the bond is always the wall's own, so the continuity sees the
// wall's true normal motion); free slip keeps only the part along the bond.
// With `density_gradient`, the wall points also enter the raw sum of grad rho with their
// density rho_w (Adami, from the extrapolated pressure), so that the gradient next to a
// wall sees the hydrostatic stratification continue into it.
template <int D>
void FluidSolidStep<D>::add_wall_velocity_gradient(const PointStore<D>& solid,
                                                    bool density_gradient) {
  const long n = static_cast<long>(points_.size());
  const bool walls_rho = density_gradient && wall_rho_.size() == solid.size();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i)
    for (std::int64_t k = wall_offset()[i]; k < wall_offset()[i + 1]; ++k) {
      const Index w = wall_partner()[k];
      const Vec<D> Y = solid.position[w] - points_.position[i];
      const double r = Y.norm();
      const Vec<D> vi = points_.velocity[i];
      const Vec<D> vs = solid.velocity[w];
      Vec<D> rel = vs - vi;
      if (r > 0) {
        const Vec<D> N = Y / r;
        const Vec<D> along = N.dot(vs - vi) * N;
        if (free_slip_) {
          rel = along;
        } else if (adami_) {
          const Vec<D> vt = 2.0 * vs - wall_vbar_[w] - vi;
          rel = along + (vt - N.dot(vt) * N);
        }
      }
      fields_.grad_v[i].noalias() += (wall_weight_[k] * rel) * Y.transpose();
      if (walls_rho) fields_.grad_rho[i] += (wall_weight_[k] * (wall_rho_[w] - points_.density[i])) * Y;
    }
}

template <int D>
void FluidSolidStep<D>::wall_forces(const PointStore<D>& solid) {
  const long n = static_cast<long>(points_.size());
  const double rep = material_.C_RF * material_.c0 * material_.c0 * (2.0 / 3.0);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    Vec<D> sum = Vec<D>::Zero();
    for (std::int64_t k = wall_offset()[i]; k < wall_offset()[i + 1]; ++k) {
      const Index w = wall_partner()[k];
      const Vec<D> Y = solid.position[w] - points_.position[i];
      // T_f: the fluid point's own sigma M^-1 (paper), plus the wall's extrapolated
      // pressure with the fluid point's M^-1 (Adami, symmetric form).
      Mat<D> P = fields_.stress_shape[i];
      if (adami_) P -= wall_p_[w] * fields_.shape_inv[i];
      Vec<D> f = wall_weight_[k] * (P * Y);  // force density on i [N/m^3]
      // T_r (Eqs. 33-34): an acceleration times the fluid density, |Y| < dx only.
      const double r = Y.norm();
      if (r < dx_ && rep > 0) {
        const double re = std::max(r, 0.1 * dx_);
        f -= (points_.density[i] * rep * (1.0 - r / dx_) * wall_intact(solid, w) / (re * re)) * Y;
      }
      wall_pair_force_[k] = points_.volume[i] * f;
      sum += f;
    }
    fields_.force[i] += sum;
  }
  // The reaction on each solid point, gathered over its transposed wall family
  // (ascending fluid index, as the serial scatter summed it).
  reaction_.assign(solid.size(), Vec<D>::Zero());
  const long nw =
      wall_t_.offset.empty() ? 0 : static_cast<long>(std::min(solid.size(), wall_t_.offset.size() - 1));
#pragma omp parallel for schedule(static)
  for (long w = 0; w < nw; ++w) {
    if ((solid.flags[w] & kRigid) || static_cast<std::size_t>(w) >= solid_count_) continue;  // images: none
    Vec<D> r = Vec<D>::Zero();
    for (std::int64_t s = wall_t_.offset[w]; s < wall_t_.offset[w + 1]; ++s)
      r -= wall_pair_force_[wall_t_.entry[s]] / solid.volume[w];
    reaction_[w] = r;
  }
}

// A held fluid keeps its density and is at rest, but it must stay against the solid it
// loads: a crack face that opens by a sizeable share of dx under a held fluid that stays
// put sees a weaker coupling force (the Sneddon aperture error grew with the pressure:
// 0.023 at 1 MPa, 0.043 at 17.5 MPa, dx = 0.1 m). So each held point moves with the solid
// around it: y = y0 + sum w u_s / sum w over the real solid points within 2 delta of y0
// (u_s = y_s - X_s, w = omega(r/2)); with no solid point there it stays put.
template <int D>
void FluidSolidStep<D>::follow_solid(const PointStore<D>& solid, std::size_t solid_count) {
  const long n = static_cast<long>(points_.size());
  if (!follow_built_) {
    follow_built_ = true;
    const double radius = 2.0 * influence_.horizon;
    CellGrid<D> grid(solid.reference, radius);
    follow_offset_.assign(points_.size() + 1, 0);
    for (long i = 0; i < n; ++i) {
      if (points_.flags[i] & kFluidHeld)
        grid.for_each_within(initial_position_[i], radius, [&](Index j) {
          if (static_cast<std::size_t>(j) >= solid_count) return;
          follow_partner_.push_back(j);
          const double r2 = (solid.reference[j] - initial_position_[i]).squaredNorm();
          follow_weight_.push_back(influence_.from_r2(0.25 * r2));
        });
      follow_offset_[i + 1] = static_cast<std::int64_t>(follow_partner_.size());
    }
  }
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (!(points_.flags[i] & kFluidHeld) || follow_offset_[i + 1] == follow_offset_[i]) continue;
    Vec<D> u = Vec<D>::Zero();
    double sum = 0;
    for (std::int64_t k = follow_offset_[i]; k < follow_offset_[i + 1]; ++k) {
      const Index j = follow_partner_[k];
      u += follow_weight_[k] * (solid.position[j] - solid.reference[j]);
      sum += follow_weight_[k];
    }
    points_.position[i] = initial_position_[i] + u / sum;
  }
}

template <int D>
void FluidSolidStep<D>::compute(const PointStore<D>& solid, std::size_t solid_count, long step) {
  if (empty()) return;
  if (has_held_) follow_solid(solid, solid_count);
  const FluidFamily& fam = list_.update(points_.position);
  build_wall_families(solid, solid_count);
  compute_pressure(points_, material_);
  wall_pressures(solid);
  if (material_.reinit_interval > 0 && step > 0 && step % material_.reinit_interval == 0) {
    shepard_with_walls(solid);
    compute_pressure(points_, material_);
    wall_pressures(solid);
  }
  // Two fused sweeps over the families (fluid/fluid_fused_passes.hpp): M, the raw
  // velocity gradient and the viscosity rates; then momentum and artificial viscosity.
  accumulate_shape_gradient_and_viscosity_rates(points_, fam, list_.weights(), material_, fields_);
  add_wall_shape(solid);
  finalize_shape_tensors(points_, material_, ref_, fields_);
  compute_pressure(points_, material_);  // the surface clamp with this step's flags
  add_wall_velocity_gradient(solid);
  finalize_velocity_gradient(points_, fields_);
  compute_stress(points_, material_, fields_);
  finalize_viscosity_factors(points_, material_, material_.horizon(dx_), fields_);
  compute_momentum_and_viscosity(points_, fam, list_.weights(), material_, gravity_, fields_);
  wall_forces(solid);
  prescribe_inflow_forces();  // inflow points are not kicked (fluid_inflow.cpp)
}

template <int D>
void FluidSolidStep<D>::add_reaction(PointStore<D>& solid) const {
  if (empty()) return;
  const std::size_t n = std::min(reaction_.size(), solid.size());
  for (std::size_t w = 0; w < n; ++w) solid.force[w] += reaction_[w];
}

template <int D>
void FluidSolidStep<D>::advance(const PointStore<D>& solid, double dt) {
  if (empty()) return;
  const long n = static_cast<long>(points_.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i)
    if (!(points_.flags[i] & kFluidHeld)) points_.velocity[i] += (dt / points_.density[i]) * fields_.force[i];
  // Continuity with the updated velocity (symplectic order, NOTES §3), families of y^n.
  const bool shift = material_.C_PST > 0;
  const bool gradient = shift || material_.density_diffusion > 0;
  const FluidFamily& fam = list_.family();
  accumulate_velocity_gradient(points_, fam, list_.weights(), fields_, gradient);
  add_wall_velocity_gradient(solid, gradient);
  finalize_velocity_gradient(points_, fields_, gradient);
  add_density_diffusion(points_, fam, list_.weights(), material_, ref_, dx_, fields_);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (points_.flags[i] & kFluidHeld) continue;  // held: density and position fixed
    points_.density[i] += dt * fields_.density_rate[i];
    points_.position[i] += dt * points_.velocity[i];
  }
  if (material_.surface_density_floor) {
    // The free surface is at p = 0: a density below rho(p = 0) on a surface point comes
    // from the truncated continuity sum (no tension to restore it), not from physics.
    const double rho_free = tait_density(material_, 0.0);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
      if ((points_.flags[i] & kFluidSurface) && points_.density[i] < rho_free)
        points_.density[i] = rho_free;
  }
  points_.update_volumes();
  if (shift) {
    // Wall points are not in the shift sum, so it would push a point next to a wall into
    // the wall (the dam break leaked through its bottom): points with a wall neighbour
    // (wall families of the last compute()) are not shifted. Their flag is set for this
    // call only; points the user excluded stay excluded.
    std::vector<Index> held;
    for (long i = 0; i < n; ++i)
      if (static_cast<std::size_t>(i + 1) < wall_offset().size() && wall_offset()[i + 1] > wall_offset()[i] &&
          !(points_.flags[i] & kFluidNoShift)) {
        points_.flags[i] |= kFluidNoShift;
        held.push_back(static_cast<Index>(i));
      }
    compute_shift(points_, fam, material_, dx_, dt, material_.v_max, fields_);
    apply_shift(points_, fields_);
    for (const Index i : held) points_.flags[i] &= static_cast<std::uint8_t>(~kFluidNoShift);
  }
  apply_inflow(dt);  // prescribed points and new slabs at the inlet (fluid_inflow.cpp)
}

template <int D>
void FluidSolidStep<D>::check(long step, double time, double dt) const {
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
                                   points_.global_id[bad],
                                   spec_.fluids[fluid_of_point_[bad]].name, at));
}

template <int D>
FluidReport FluidSolidStep<D>::report(const PointStore<D>& solid) const {
  FluidReport r;
  const std::size_t n = points_.size();
  for (std::size_t i = 0; i < n; ++i) {
    r.mass += points_.mass[i];
    r.kinetic += 0.5 * points_.mass[i] * points_.velocity[i].squaredNorm();
    r.potential -= points_.mass[i] * gravity_.dot(points_.position[i] - initial_position_[i]);
    bool inside = false;
    if (wall_offset().size() == n + 1)
      for (std::int64_t k = wall_offset()[i]; k < wall_offset()[i + 1] && !inside; ++k) {
        const Index w = wall_partner()[k];
        if (intact(solid, w) > 0.5 &&
            (solid.position[w] - points_.position[i]).squaredNorm() < 0.25 * dx_ * dx_)
          inside = true;
      }
    for (const BodySpec& body : spec_.bodies)
      if (!inside && body.rigid && body.region->contains(to3<D>(points_.position[i]), D, 0.0))
        inside = true;
    if (inside) ++r.penetrations;
  }
  return r;
}

template <int D>
FieldRegistry FluidSolidStep<D>::output_fields() const {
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

template class FluidSolidStep<2>;
template class FluidSolidStep<3>;

}  // namespace perifrac
