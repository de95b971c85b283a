// Angle helpers: wrapping, unwrapping and degree conversion.
#pragma once

#include <numbers>

namespace tava {

constexpr double deg_to_rad(double degrees) { return degrees * std::numbers::pi / 180.0; }
constexpr double rad_to_deg(double radians) { return radians * 180.0 / std::numbers::pi; }

// Wraps an angle into (-pi, pi].
double wrap_angle(double radians);

// Returns the angle equal to `wrapped` modulo 2*pi that lies closest to `reference`, so a
// sequence of wrapped readings becomes continuous (an azimuth crossing +-pi does not jump).
double unwrap_angle(double reference, double wrapped);

// The signed smallest rotation from `from` to `to`, in (-pi, pi].
double angle_difference(double to, double from);

}  // namespace tava
