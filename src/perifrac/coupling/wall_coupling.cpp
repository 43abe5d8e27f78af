#include "perifrac/coupling/wall_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "perifrac/core/resize_with_slack.hpp"
#include "perifrac/fluid/equation_of_state.hpp"

namespace perifrac {

namespace {

// Share of a solid point that acts as a wall (Eq. 32): 1 - damage; rigid points are intact.
template <int D>
double intact(const PointStore<D>& solid, Index w) {
  return (solid.flags[w] & kRigid) ? 1.0 : std::max(0.0, 1.0 - solid.damage[w]);
}

}  // namespace

template <int D>
WallCoupling<D>::WallCoupling(const FluidSystem<D>& fluid, WallCouplingOptions options)
    : options_(options),
      material_(fluid.material()),
      dx_(fluid.spacing()),
      gravity_(fluid.gravity()),
      walls_(fluid.influence().horizon, 0.3 * fluid.spacing(), fluid.influence().inv_width2,
             options.mirror_walls ? 0.5 * fluid.spacing() : 0.0) {}

template <int D>
void WallCoupling<D>::set_mirror_roots(const std::vector<std::pair<Index, Index>>& roots,
                                       const std::vector<Vec<D>>& signs) {
  if (signs.size() != roots.size()) throw std::logic_error("wall coupling: one reflection per mirror image");
  root_of_.clear();
  sign_of_.clear();
  for (std::size_t k = 0; k < roots.size(); ++k) {
    const auto [image, root] = roots[k];
    if (root_of_.size() <= static_cast<std::size_t>(image)) {
      root_of_.resize(image + 1, -1);
      sign_of_.resize(image + 1, Vec<D>::Ones());
    }
    root_of_[image] = root;
    sign_of_[image] = signs[k];
  }
  walls_.invalidate();
}

template <int D>
void WallCoupling<D>::gather_walls(const PointStore<D>& solid) {
  const long n = static_cast<long>(samples_.size());
  wall_y_.resize(n);
  wall_intact_.resize(n);
#pragma omp parallel for schedule(static)
  for (long w = 0; w < n; ++w) {
    const Index p = samples_.parent[w];
    wall_y_[w] = solid.position[p] + samples_.offset[w];
    wall_intact_[w] = intact(solid, root(p));
  }
}

template <int D>
void WallCoupling<D>::build_families(const FluidSystem<D>& fluid, const PointStore<D>& solid) {
  gather_walls(solid);
  solid_count_ = samples_.real_count;
  // With mirror_walls the images that stand for solid are walls too (the wall list decides
  // which at each rebuild). A symmetry plane mirrors the solid; the fluid on the far side is
  // the user's (a fluid region that reaches across the plane, as the Sneddon case's x = 0
  // share). An image with fluid on it is where the mirrored fluid is, not solid; every other
  // image is the mirrored solid, and without it the fluid next to the plane had a truncated
  // M that pushed the face harder (Sneddon: 1.8 % at x = 0.1 l).
  const FluidPoints<D>& points = fluid.points();
  const FluidFamily& walls = walls_.update(points.position, wall_y_, solid_count_);
  const long n = static_cast<long>(points.size());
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
      wall_weight_[k] = omega[k] * wall_intact_[w] * samples_.volume[w];
    }
  // Per wall point: its wall bonds in ascending fluid index, so that wall_pressures and
  // the reaction gather (no races) and add in the order of the serial scatter they replace.
  transpose_csr(walls.offset, walls.partner, samples_.size(), wall_t_);
}

// Adami et al. (2012): p_w = sum_f [p_f + rho_f (g - a_w).(y_w - y_f)] W / sum W,
// clamped >= 0, rho_w = rho(p_w); and vbar_w = sum v_f W / sum W.
// A gather per solid point over its transposed wall family (ascending fluid index).
template <int D>
void WallCoupling<D>::wall_pressures(const FluidSystem<D>& fluid, const PointStore<D>& solid) {
  const FluidPoints<D>& points = fluid.points();
  const std::size_t ns = samples_.size();
  wall_p_.assign(ns, 0.0);
  wall_den_.assign(ns, 0.0);
  wall_rho_.assign(ns, material_.rho0);
  wall_vbar_.assign(ns, Vec<D>::Zero());
  const long nw = wall_t_.offset.empty() ? 0 : static_cast<long>(std::min(ns, wall_t_.offset.size() - 1));
  const double* wall_omega = walls_.weights().data();  // omega(|Y|) per wall bond, raw
#pragma omp parallel for schedule(static)
  for (long w = 0; w < nw; ++w) {
    const std::int64_t begin = wall_t_.offset[w], end = wall_t_.offset[w + 1];
    if (begin == end) continue;
    // a_w: solid.force holds the total force density of the last evaluation (the step
    // plan evaluates the fluid before the solid's loads are summed anew).
    const Index ps = parent(static_cast<std::size_t>(w));
    const bool at_rest = (solid.flags[ps] & kRigid) || options_.walls_at_rest;
    Vec<D> a_w = Vec<D>::Zero();
    if (!at_rest) {
      // A mirror image moves as its root reflected, so it accelerates as the root does,
      // reflected (an image has no force of its own: no bonds, no loads).
      const Index source = root(ps);
      a_w = solid.force[source] / solid.density[source];
      if (is_image(ps)) a_w = a_w.cwiseProduct(sign_of_[ps]);
    }
    double p = 0, den = 0;
    Vec<D> vbar = Vec<D>::Zero();
    for (std::int64_t s = begin; s < end; ++s) {
      const Index i = wall_t_.row[s];
      const double W = wall_omega[wall_t_.entry[s]];
      p += W * (points.pressure[i] +
                points.density[i] * (gravity_ - a_w).dot(wall_y_[w] - points.position[i]));
      den += W;
      vbar += W * points.velocity[i];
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
void WallCoupling<D>::add_shape(FluidSystem<D>& fluid, const PointStore<D>&) const {
  const FluidPoints<D>& points = fluid.points();
  FluidFields<D>& fields = fluid.fields();
  const auto [first, last] = fluid.rows();  // this rank's block (FluidSystem gathers the rest)
#pragma omp parallel for schedule(static)
  for (long i = first; i < last; ++i)
    for (std::int64_t k = offset()[i]; k < offset()[i + 1]; ++k) {
      const Vec<D> Y = wall_y_[partner()[k]] - points.position[i];
      const double wv = wall_weight_[k];
      fields.shape[i].noalias() += (wv * Y) * Y.transpose();
      fields.support_grad[i] += wv * Y;
      fields.support[i] += wv;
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
void WallCoupling<D>::add_velocity_gradient(FluidSystem<D>& fluid, const PointStore<D>& solid,
                                            bool density_gradient) const {
  const FluidPoints<D>& points = fluid.points();
  FluidFields<D>& fields = fluid.fields();
  const auto [first, last] = fluid.rows();  // this rank's block (FluidSystem gathers the rest)
  const bool walls_rho = density_gradient && wall_rho_.size() == samples_.size();
#pragma omp parallel for schedule(static)
  for (long i = first; i < last; ++i)
    for (std::int64_t k = offset()[i]; k < offset()[i + 1]; ++k) {
      const Index w = partner()[k];
      const Vec<D> Y = wall_y_[w] - points.position[i];
      const double r = Y.norm();
      const Vec<D> vi = points.velocity[i];
      const Vec<D> vs = solid.velocity[parent(static_cast<std::size_t>(w))];
      Vec<D> rel = vs - vi;
      if (r > 0) {
        const Vec<D> N = Y / r;
        const Vec<D> along = N.dot(vs - vi) * N;
        if (options_.free_slip) {
          rel = along;
        } else if (options_.adami) {
          const Vec<D> vt = 2.0 * vs - wall_vbar_[w] - vi;
          rel = along + (vt - N.dot(vt) * N);
        }
      }
      fields.grad_v[i].noalias() += (wall_weight_[k] * rel) * Y.transpose();
      if (walls_rho) fields.grad_rho[i] += (wall_weight_[k] * (wall_rho_[w] - points.density[i])) * Y;
    }
}

template <int D>
void WallCoupling<D>::forces(FluidSystem<D>& fluid, const PointStore<D>& solid) {
  const FluidPoints<D>& points = fluid.points();
  FluidFields<D>& fields = fluid.fields();
  const auto [first, last] = fluid.rows();  // this rank's block (FluidSystem gathers the rest)
  const double rep = material_.C_RF * material_.c0 * material_.c0 * (2.0 / 3.0);
#pragma omp parallel for schedule(static)
  for (long i = first; i < last; ++i) {
    Vec<D> sum = Vec<D>::Zero();
    for (std::int64_t k = offset()[i]; k < offset()[i + 1]; ++k) {
      const Index w = partner()[k];
      const Vec<D> Y = wall_y_[w] - points.position[i];
      // T_f: the fluid point's own sigma M^-1 (paper), plus the wall's extrapolated
      // pressure with the fluid point's M^-1 (Adami, symmetric form).
      Mat<D> P = fields.stress_shape[i];
      if (options_.adami) P -= wall_p_[w] * fields.shape_inv[i];
      Vec<D> f = wall_weight_[k] * (P * Y);  // force density on i [N/m^3]
      // T_r (Eqs. 33-34): an acceleration times the fluid density, |Y| < r0 only, r0 = dx
      // on one lattice (the rest distance, rest_distance()).
      const double r = Y.norm();
      const double r0 = samples_.rest[w];
      if (r < r0 && rep > 0) {
        const double re = std::max(r, 0.1 * r0);
        f -= (points.density[i] * rep * (1.0 - r / r0) * wall_intact_[w] / (re * re)) * Y;
      }
      wall_pair_force_[k] = points.volume[i] * f;
      sum += f;
    }
    fields.force[i] += sum;
  }
  fluid.row_share().gather_bonds(wall_pair_force_, offset());  // the reaction sums every block's pairs
  // The reaction on each solid point: each wall point's pairs gathered over its transposed
  // wall family (ascending fluid index, as the serial scatter summed it), then added to the
  // point it moves with (itself, on the fluid's lattice: the same sum as before).
  const long nw = wall_t_.offset.empty()
                      ? 0
                      : static_cast<long>(std::min(samples_.size(), wall_t_.offset.size() - 1));
  wall_reaction_.assign(static_cast<std::size_t>(nw), Vec<D>::Zero());
#pragma omp parallel for schedule(static)
  for (long w = 0; w < nw; ++w) {
    const Index ps = parent(static_cast<std::size_t>(w));
    if ((solid.flags[ps] & kRigid) || static_cast<std::size_t>(w) >= solid_count_) continue;  // images: none
    Vec<D> r = Vec<D>::Zero();
    for (std::int64_t s = wall_t_.offset[w]; s < wall_t_.offset[w + 1]; ++s)
      r -= wall_pair_force_[wall_t_.entry[s]] / solid.volume[ps];
    wall_reaction_[w] = r;
  }
  reaction_.assign(solid.size(), Vec<D>::Zero());
  for (long w = 0; w < nw; ++w) reaction_[parent(static_cast<std::size_t>(w))] += wall_reaction_[w];
}

template <int D>
void WallCoupling<D>::add_reaction(PointStore<D>& solid) const {
  const std::size_t n = std::min(reaction_.size(), solid.size());
  for (std::size_t w = 0; w < n; ++w) solid.force[w] += reaction_[w];
}

template <int D>
void WallCoupling<D>::add_reaction(PointStore<D>& solid, const std::vector<Index>& whole_of_local) const {
  for (std::size_t i = 0; i < solid.owned; ++i) {
    const auto w = static_cast<std::size_t>(whole_of_local[i]);
    if (w < reaction_.size()) solid.force[i] += reaction_[w];
  }
}

template <int D>
long WallCoupling<D>::penetrations(const FluidSystem<D>& fluid, const PointStore<D>& solid,
                                   const std::vector<RegionPtr>& rigid_regions) const {
  const FluidPoints<D>& points = fluid.points();
  const std::size_t n = points.size();
  long count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    bool inside = false;
    if (offset().size() == n + 1)
      for (std::int64_t k = offset()[i]; k < offset()[i + 1] && !inside; ++k) {
        const Index w = partner()[k];
        const Index ps = parent(static_cast<std::size_t>(w));
        const double r0 = samples_.rest[w];
        if (intact(solid, ps) > 0.5 &&
            (solid.position[ps] + samples_.offset[w] - points.position[i]).squaredNorm() < 0.25 * r0 * r0)
          inside = true;
      }
    for (const RegionPtr& region : rigid_regions)
      if (!inside && region->contains(to3<D>(points.position[i]), D, 0.0)) inside = true;
    if (inside) ++count;
  }
  return count;
}

template class WallCoupling<2>;
template class WallCoupling<3>;

}  // namespace perifrac
