#pragma once
// Per-point fields derived anew every step by the fluid kernels (structure of
// arrays). Each kernel writes only its own point's entries; the gathers read the
// partners' entries written by an earlier pass.
#include <vector>

#include "perifrac/core/types.hpp"

namespace perifrac {

template <int D>
struct FluidFields {
  std::vector<Mat<D>> shape;         // M = sum omega Y (x) Y V' (Eq. 18), as accumulated
  std::vector<Mat<D>> shape_inv;     // M^-1 with the smallest eigenvalues floored
  std::vector<Mat<D>> grad_v;        // L = [sum omega (v' - v) (x) Y V'] M^-1 (Eq. 17)
  std::vector<Mat<D>> stress_shape;  // sigma M^-1, the per-point factor of Eq. 23
  std::vector<Vec<D>> support_grad;  // sum omega Y V': points into the fluid (grad of support)
  std::vector<Vec<D>> grad_rho;      // M^-1 sum omega (rho' - rho) Y V' (for shifting)
  std::vector<Vec<D>> force;         // force density rho dv/dt [N/m^3] of compute_momentum
  std::vector<Vec<D>> shift;         // delta x of the last compute_shift
  std::vector<double> support;       // gamma = sum omega V' (Eq. 26, the point excluded)
  std::vector<double> density_rate;  // D rho / Dt = -rho tr L (Eq. 22)
  std::vector<double> av_phi;        // phi of Eq. 28 (of the last artificial-viscosity call)
  std::vector<double> av_linear;     // per-point AV factors (scratch of the AV gather)
  std::vector<double> av_quadratic;

  std::size_t size() const { return shape.size(); }

  void resize(std::size_t n) {
    shape.resize(n, Mat<D>::Zero());
    shape_inv.resize(n, Mat<D>::Zero());
    grad_v.resize(n, Mat<D>::Zero());
    stress_shape.resize(n, Mat<D>::Zero());
    support_grad.resize(n, Vec<D>::Zero());
    grad_rho.resize(n, Vec<D>::Zero());
    force.resize(n, Vec<D>::Zero());
    shift.resize(n, Vec<D>::Zero());
    support.resize(n, 0.0);
    density_rate.resize(n, 0.0);
    av_phi.resize(n, 0.0);
    av_linear.resize(n, 0.0);
    av_quadratic.resize(n, 0.0);
  }

  std::size_t bytes() const {
    return size() * (4 * sizeof(Mat<D>) + 4 * sizeof(Vec<D>) + 5 * sizeof(double));
  }
};

}  // namespace perifrac
