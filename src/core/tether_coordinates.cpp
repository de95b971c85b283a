#include "tava/core/tether_coordinates.hpp"

#include <algorithm>
#include <cmath>

namespace tava {

TetherCoordinates to_tether(const Vec3& offset) {
  TetherCoordinates tether;
  tether.length = offset.norm();
  if (tether.length == 0.0) {
    return tether;
  }
  // Clamp guards asin against |z| / L exceeding 1 by rounding.
  tether.elevation = std::asin(std::clamp(offset.z() / tether.length, -1.0, 1.0));
  tether.azimuth =
      (offset.x() == 0.0 && offset.y() == 0.0) ? 0.0 : std::atan2(offset.y(), offset.x());
  return tether;
}

Vec3 to_cartesian(const TetherCoordinates& tether) {
  const double cos_elevation = std::cos(tether.elevation);
  return {tether.length * cos_elevation * std::cos(tether.azimuth),
          tether.length * cos_elevation * std::sin(tether.azimuth),
          tether.length * std::sin(tether.elevation)};
}

Mat3 tether_jacobian(const TetherCoordinates& tether) {
  const double length = tether.length;
  const double cos_t = std::cos(tether.elevation);
  const double sin_t = std::sin(tether.elevation);
  const double cos_p = std::cos(tether.azimuth);
  const double sin_p = std::sin(tether.azimuth);
  Mat3 jacobian;
  jacobian << cos_t * cos_p, -length * sin_t * cos_p, -length * cos_t * sin_p,  //
      cos_t * sin_p, -length * sin_t * sin_p, length * cos_t * cos_p,           //
      sin_t, length * cos_t, 0.0;
  return jacobian;
}

TetherJacobianInverse inverse_tether_jacobian(const TetherCoordinates& tether, double tolerance) {
  TetherJacobianInverse inverse;
  const double length = tether.length;
  const double cos_t = std::cos(tether.elevation);
  if (std::abs(length) < tolerance) {
    inverse.singularity = TetherSingularity::kOrigin;
    return inverse;
  }
  if (std::abs(cos_t) < tolerance) {
    inverse.singularity = TetherSingularity::kZenith;
    return inverse;
  }
  const double sin_t = std::sin(tether.elevation);
  const double cos_p = std::cos(tether.azimuth);
  const double sin_p = std::sin(tether.azimuth);
  // Rows are the gradients of L, theta and phi with respect to (x, y, z).
  inverse.matrix << cos_t * cos_p, cos_t * sin_p, sin_t,                 //
      -sin_t * cos_p / length, -sin_t * sin_p / length, cos_t / length,  //
      -sin_p / (length * cos_t), cos_p / (length * cos_t), 0.0;
  return inverse;
}

}  // namespace tava
