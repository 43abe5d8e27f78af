#include "perifrac/fluid/fluid_filters.hpp"

#include <algorithm>
#include <cmath>

namespace perifrac {

template <int D>
void shepard_filter(FluidPoints<D>& points, const FluidFamily& family,
                    const std::vector<double>& omega, bool skip_surface) {
  const long n = static_cast<long>(points.size());
  std::vector<double> filtered(points.size());
  const double* m = points.mass.data();
  const double* V = points.volume.data();
  const std::int64_t* offset = family.offset.data();
  const Index* partner = family.partner.data();
  const double* w = omega.data();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (skip_surface && (points.flags[i] & kFluidSurface)) {
      filtered[i] = points.density[i];
      continue;
    }
    double sm = m[i], sv = V[i];
    for (std::int64_t k = offset[i]; k < offset[i + 1]; ++k) {
      const Index j = partner[k];
      sm += w[k] * m[j];
      sv += w[k] * V[j];
    }
    filtered[i] = sm / sv;
  }
  points.density.swap(filtered);
  points.update_volumes();
}

template <int D>
void compute_shift(const FluidPoints<D>& points, const FluidFamily& family,
                   const FluidMaterial& material, double dx, double dt, double v_shift,
                   FluidFields<D>& fields) {
  const long n = static_cast<long>(points.size());
  fields.shift.resize(points.size());
  const double scale = -material.C_PST * v_shift * dt;
  const double cap = material.shift_cap * dx;
  const Vec<D>* y = points.position.data();
  const std::int64_t* offset = family.offset.data();
  const Index* partner = family.partner.data();
  constexpr std::uint8_t frozen = kFluidPrescribed | kFluidNoShift;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    Vec<D> shift = Vec<D>::Zero();
    const std::int64_t begin = offset[i], end = offset[i + 1];
    if (scale != 0 && begin != end && !(points.flags[i] & frozen)) {
      const Vec<D> yi = y[i];
      double rsum = 0;
      for (std::int64_t k = begin; k < end; ++k) rsum += (y[partner[k]] - yi).norm();
      const double rbar = rsum / static_cast<double>(end - begin);
      Vec<D> R = Vec<D>::Zero();
      for (std::int64_t k = begin; k < end; ++k) {
        const Vec<D> Y = y[partner[k]] - yi;
        const double r2 = Y.squaredNorm();
        if (!(r2 > 0)) continue;  // coincident points: no direction
        // (rbar / r)^2 N = rbar^2 Y / r^3
        R += (rbar * rbar / (r2 * std::sqrt(r2))) * Y;
      }
      shift = scale * R;
      if (points.flags[i] & kFluidSurface) {
        const Vec<D>& g = fields.support_grad[i];
        const double g2 = g.squaredNorm();
        if (g2 > 0)
          shift -= (shift.dot(g) / g2) * g;  // keep the tangential part
        else
          shift.setZero();
      }
      const double len = shift.norm();
      if (len > cap) shift *= cap / len;
    }
    fields.shift[i] = shift;
  }
}

template <int D>
void apply_shift(FluidPoints<D>& points, const FluidFields<D>& fields) {
  const long n = static_cast<long>(points.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const Vec<D>& s = fields.shift[i];
    points.position[i] += s;
    points.velocity[i] += fields.grad_v[i] * s;
    points.density[i] += fields.grad_rho[i].dot(s);
    points.volume[i] = points.mass[i] / points.density[i];
  }
}

#define PERIFRAC_INSTANTIATE(D)                                                             \
  template void shepard_filter<D>(FluidPoints<D>&, const FluidFamily&,                      \
                                  const std::vector<double>&, bool);                        \
  template void compute_shift<D>(const FluidPoints<D>&, const FluidFamily&,                 \
                                 const FluidMaterial&, double, double, double,              \
                                 FluidFields<D>&);                                          \
  template void apply_shift<D>(FluidPoints<D>&, const FluidFields<D>&);
PERIFRAC_INSTANTIATE(2)
PERIFRAC_INSTANTIATE(3)
#undef PERIFRAC_INSTANTIATE

}  // namespace perifrac
