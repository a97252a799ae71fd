#pragma once
// 3-vectors are Eigen fixed-size vectors: expression templates inline to scalar code in the kernels.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sid {
using Vec3 = Eigen::Vector3d;
}  // namespace sid
