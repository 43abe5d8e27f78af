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

}  // namespace perifrac
