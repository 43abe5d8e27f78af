#include "perifrac/fluid/fluid_forces.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "perifrac/fluid/equation_of_state.hpp"

namespace perifrac {

namespace {

// out[k] = 1 / |y[partner[k]] - yi| for k < count (0 where the points coincide). The
// gather loop is scalar; the sqrt and division run 8 lanes at a time over the contiguous
// |Y|^2 (explicitly: with errno-setting std::sqrt GCC keeps that loop scalar).
template <int D>
void inverse_distances(const Vec<D>* y, const Vec<D>& yi, const Index* partner, std::int64_t count,
                       std::vector<double>& out) {
  if (out.size() < static_cast<std::size_t>(count)) out.resize(static_cast<std::size_t>(count));
  double* r2 = out.data();
  for (std::int64_t k = 0; k < count; ++k) r2[k] = (y[partner[k]] - yi).squaredNorm();
#if defined(__AVX512F__)
  const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  for (std::int64_t k = 0; k < count; k += 8) {
    const std::int64_t left = count - k;
    const __mmask8 lanes = left >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << left) - 1u);
    const __m512d x = _mm512_maskz_loadu_pd(lanes, r2 + k);
    const __mmask8 positive = _mm512_cmp_pd_mask(x, zero, _CMP_GT_OQ);
    _mm512_mask_storeu_pd(r2 + k, lanes, _mm512_maskz_div_pd(positive, one, _mm512_maskz_sqrt_pd(lanes, x)));
  }
#else
  for (std::int64_t k = 0; k < count; ++k) r2[k] = r2[k] > 0 ? 1.0 / std::sqrt(r2[k]) : 0.0;
#endif
}

}  // namespace

template <int D>
void compute_pressure(FluidPoints<D>& points, const FluidMaterial& material) {
  const long n = static_cast<long>(points.size());
  points.pressure.resize(points.size());
  const PressureClamp clamp = material.clamp;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    double p = tait_pressure(material, points.density[i]);
    if (p < 0 && (clamp == PressureClamp::all ||
                  (clamp == PressureClamp::surface && (points.flags[i] & kFluidSurface))))
      p = 0;
    points.pressure[i] = p;
  }
}

template <int D>
Mat<D> fluid_stress(double p, const Mat<D>& L, double mu) {
  const double volumetric = L.trace() / D;
  Mat<D> sigma = mu * (L + L.transpose());
  sigma.diagonal().array() -= p + 2.0 * mu * volumetric;
  return sigma;
}

template <int D>
void compute_stress(const FluidPoints<D>& points, const FluidMaterial& material,
                    FluidFields<D>& fields) {
  const long n = static_cast<long>(points.size());
  const double mu = material.mu;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i)
    fields.stress_shape[i] =
        fluid_stress<D>(points.pressure[i], fields.grad_v[i], mu) * fields.shape_inv[i];
}

template <int D>
void compute_momentum(const FluidPoints<D>& points, const FluidFamily& family,
                      const std::vector<double>& omega, const Vec<D>& gravity,
                      FluidFields<D>& fields) {
  const long n = static_cast<long>(points.size());
  const Vec<D>* y = points.position.data();
  const double* V = points.volume.data();
  const std::int64_t* offset = family.offset.data();
  const Index* partner = family.partner.data();
  const double* w = omega.data();
  const Mat<D>* P = fields.stress_shape.data();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    Vec<D> own = Vec<D>::Zero();    // sum omega Y V_j  (times P_i at the end)
    Vec<D> other = Vec<D>::Zero();  // sum omega P_j Y V_j
    const Vec<D> yi = y[i];
    for (std::int64_t k = offset[i]; k < offset[i + 1]; ++k) {
      const Index j = partner[k];
      const Vec<D> wY = (w[k] * V[j]) * (y[j] - yi);
      own += wY;
      other.noalias() += P[j] * wY;
    }
    fields.force[i] = P[i] * own + other + points.density[i] * gravity;
  }
}

template <int D>
void add_artificial_viscosity(const FluidPoints<D>& points, const FluidFamily& family,
                              const std::vector<double>& omega, const FluidMaterial& material,
                              double horizon, FluidFields<D>& fields,
                              std::vector<Vec<D>>& force) {
  if (material.C_l == 0 && material.C_q == 0) return;
  const long n = static_cast<long>(points.size());
  const Vec<D>* y = points.position.data();
  const Vec<D>* v = points.velocity.data();
  const double* V = points.volume.data();
  const std::int64_t* offset = family.offset.data();
  const Index* partner = family.partner.data();
  const double* w = omega.data();
  fields.av_phi.resize(points.size());
  fields.av_linear.resize(points.size());
  fields.av_quadratic.resize(points.size());
  force.resize(points.size(), Vec<D>::Zero());

  // Pass 1: phi_i = (1/gamma_i) sum omega (Ydot . N) V_j (Eq. 28) and the per-point
  // factors c_i = (rho0/rho_i)^2 / (gamma_i delta) of Eq. 25:
  //   linear_i = c_i rho0 C_l c0,   quadratic_i = c_i rho0 C_q min(phi_i, 0)^2.
  // Both passes need 1/|Y| per bond. Scalar sqrt and divisions share one unit and bound
  // the loop (about 30 cycles a bond for the two passes), so 1/|Y| of a whole family is
  // computed first into a buffer, in a separate loop that vectorises (8 lanes per sqrt);
  // the sums then use it. 1/|Y| = 0 for coincident points (no force, as before).
  const double* lin = fields.av_linear.data();
  const double* quad = fields.av_quadratic.data();
#pragma omp parallel
  {
    std::vector<double> inv_r;
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      const double gamma = fields.support[i];
      if (!(gamma > 0)) {
        fields.av_phi[i] = 0;
        fields.av_linear[i] = 0;
        fields.av_quadratic[i] = 0;
        continue;
      }
      const Vec<D> yi = y[i], vi = v[i];
      const std::int64_t b = offset[i], e = offset[i + 1];
      inverse_distances<D>(y, yi, partner + b, e - b, inv_r);
      double sum = 0;
      for (std::int64_t k = b; k < e; ++k) {
        const Index j = partner[k];
        sum += w[k] * V[j] * (v[j] - vi).dot(y[j] - yi) * inv_r[k - b];
      }
      const double phi = sum / gamma;
      const double rel = material.rho0 / points.density[i];
      const double c = rel * rel / (gamma * horizon) * material.rho0;
      const double compress = std::min(phi, 0.0);
      fields.av_phi[i] = phi;
      fields.av_linear[i] = c * material.C_l * material.c0;
      fields.av_quadratic[i] = c * material.C_q * compress * compress;
    }
    // Pass 2 (after the barrier of the loop above: it reads the partners' factors):
    // f_i += -sum_{approaching} omega [(q_i + q_j) + (l_i + l_j) |Ydot . N|] N V_j.
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      Vec<D> f = Vec<D>::Zero();
      const Vec<D> yi = y[i], vi = v[i];
      const double qi = quad[i], li = lin[i];
      const std::int64_t b = offset[i], e = offset[i + 1];
      inverse_distances<D>(y, yi, partner + b, e - b, inv_r);
      for (std::int64_t k = b; k < e; ++k) {
        const Index j = partner[k];
        const Vec<D> Y = y[j] - yi;
        const double ydot_y = (v[j] - vi).dot(Y);
        const double ir = inv_r[k - b];
        const double closing = -ydot_y * ir;  // |Ydot . N| where the bond closes
        const double t = (qi + quad[j]) + (li + lin[j]) * closing;
        // Separating bonds: no force; a multiply, not a branch (its sign is random).
        const double open = ydot_y < 0 ? 1.0 : 0.0;
        f -= (open * w[k] * V[j] * t * ir) * Y;
      }
      force[i] += f;
    }
  }
}

#define PERIFRAC_INSTANTIATE(D)                                                               \
  template void compute_pressure<D>(FluidPoints<D>&, const FluidMaterial&);                   \
  template Mat<D> fluid_stress<D>(double, const Mat<D>&, double);                             \
  template void compute_stress<D>(const FluidPoints<D>&, const FluidMaterial&,                \
                                  FluidFields<D>&);                                           \
  template void compute_momentum<D>(const FluidPoints<D>&, const FluidFamily&,                \
                                    const std::vector<double>&, const Vec<D>&,                \
                                    FluidFields<D>&);                                         \
  template void add_artificial_viscosity<D>(const FluidPoints<D>&, const FluidFamily&,        \
                                            const std::vector<double>&, const FluidMaterial&, \
                                            double, FluidFields<D>&, std::vector<Vec<D>>&);
PERIFRAC_INSTANTIATE(2)
PERIFRAC_INSTANTIATE(3)
#undef PERIFRAC_INSTANTIATE

}  // namespace perifrac
