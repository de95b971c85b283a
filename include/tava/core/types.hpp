// Basic geometric types shared by every module. SI units and radians throughout.
#pragma once

#include <Eigen/Core>

namespace tava {

using Vec3 = Eigen::Vector3d;    // a point or vector in metres
using Mat3 = Eigen::Matrix3d;    // rotations and Jacobians
using Index3 = Eigen::Vector3i;  // a voxel index (i, j, k) along (x, y, z)

}  // namespace tava
