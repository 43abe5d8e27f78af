#include "perifrac/fluid/fluid_diffusion.hpp"

namespace perifrac {

template <int D>
void add_density_diffusion(const FluidPoints<D>& points, const FluidFamily& family,
                           const std::vector<double>& omega, const FluidMaterial& material,
                           const FluidReference& ref, double dx, FluidFields<D>& fields) {
  if (!(material.density_diffusion > 0) || !(ref.m0 > 0)) return;
  const double kappa =
      material.density_diffusion * material.c0 * (0.5 * material.horizon(dx)) * 2.0 / ref.m0;
  const long n = static_cast<long>(points.size());
  const Vec<D>* y = points.position.data();
  const double* rho = points.density.data();
  const double* V = points.volume.data();
  const Vec<D>* g = fields.grad_rho.data();
  const std::int64_t* offset = family.offset.data();
  const Index* partner = family.partner.data();
  const double* w = omega.data();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    double sum = 0;
    const Vec<D> yi = y[i], gi = g[i];
    const double rhoi = rho[i];
    for (std::int64_t k = offset[i]; k < offset[i + 1]; ++k) {
      const Index j = partner[k];
      const double jump = (rho[j] - rhoi) - 0.5 * (gi + g[j]).dot(y[j] - yi);
      sum += w[k] * V[j] * jump;
    }
    fields.density_rate[i] += kappa * sum;
  }
}

template void add_density_diffusion<2>(const FluidPoints<2>&, const FluidFamily&,
                                       const std::vector<double>&, const FluidMaterial&,
                                       const FluidReference&, double, FluidFields<2>&);
template void add_density_diffusion<3>(const FluidPoints<3>&, const FluidFamily&,
                                       const std::vector<double>&, const FluidMaterial&,
                                       const FluidReference&, double, FluidFields<3>&);

}  // namespace perifrac
