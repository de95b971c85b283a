// Tether coordinates (L, theta, phi) relative to a reel or contact point (docs/architecture.md).
//
//   L     = |p|                 length of the straight tether segment
//   theta = asin(z / L)         elevation, up from the horizontal plane
//   phi   = atan2(y, x)         azimuth, counter-clockwise from +x
//   p     = (L cos(theta) cos(phi), L cos(theta) sin(phi), L sin(theta))
//
// The tether frame's axes are parallel to the world frame; only its origin moves.
#pragma once

#include <cmath>

#include "tava/core/types.hpp"

namespace tava {

struct TetherCoordinates {
  double length = 0.0;     // L, metres
  double elevation = 0.0;  // theta, radians in [-pi/2, pi/2]
  double azimuth = 0.0;    // phi, radians in (-pi, pi]

  // Every coordinate a number: a reading or a command worth acting on.
  bool finite() const {
    return std::isfinite(length) && std::isfinite(elevation) && std::isfinite(azimuth);
  }
};

// Cartesian offset from the tether origin to tether coordinates. At the origin (L = 0) the
// angles are undefined and returned as 0; straight above or below, azimuth is returned as 0.
TetherCoordinates to_tether(const Vec3& offset);

// Tether coordinates to the Cartesian offset from the tether origin.
Vec3 to_cartesian(const TetherCoordinates& tether);

// d(x, y, z) / d(L, theta, phi): column c is the derivative by the c-th tether coordinate.
Mat3 tether_jacobian(const TetherCoordinates& tether);

// Where the inverse Jacobian does not exist.
enum class TetherSingularity {
  kNone,    // regular point
  kZenith,  // |cos(theta)| below the tolerance: theta = +-90 degrees, azimuth is free
  kOrigin,  // L below the tolerance: both angles are free
};

struct TetherJacobianInverse {
  Mat3 matrix = Mat3::Zero();  // d(L, theta, phi) / d(x, y, z); zero when singular
  TetherSingularity singularity = TetherSingularity::kNone;
  bool singular() const { return singularity != TetherSingularity::kNone; }
};

// Analytic inverse of tether_jacobian. Near a singularity the result reports which one
// instead of returning infinities or NaN; the caller decides what to do (the velocity
// primitive switches to position control there).
TetherJacobianInverse inverse_tether_jacobian(const TetherCoordinates& tether,
                                              double tolerance = 1e-6);

}  // namespace tava
