#pragma once
// Small fixed-size vector and matrix aliases shared by every module.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace perifrac {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;
template <int D>
using Mat = Eigen::Matrix<double, D, D>;
using Vec3 = Eigen::Vector3d;

using Index = std::int32_t;  // local point index; fits 2^31 points per process

// Case-file vectors are 3D (z = 0 in 2D); the kernels use Vec<D>.
template <int D>
Vec3 to3(const Vec<D>& v) {
  Vec3 out = Vec3::Zero();
  for (int d = 0; d < D; ++d) out[d] = v[d];
  return out;
}
template <int D>
Vec<D> from3(const Vec3& v) {
  Vec<D> out;
  for (int d = 0; d < D; ++d) out[d] = v[d];
  return out;
}

}  // namespace perifrac
