#include "tava/vehicle/tethered_vehicle.hpp"

#include <cmath>
#include <string>

namespace tava {

const char* to_string(FlightState state) {
  switch (state) {
    case FlightState::kPerched:
      return "perched";
    case FlightState::kTakingOff:
      return "taking_off";
    case FlightState::kFlying:
      return "flying";
    case FlightState::kLanding:
      return "landing";
    case FlightState::kMotorsStopped:
      return "motors_stopped";
  }
  return "unknown";
}

double yaw_of(const Eigen::Quaterniond& attitude) {
  // The heading of the body's x axis in the world, R(:, 0) projected on the xy plane. Written
  // with w^2 + x^2 - y^2 - z^2 rather than 1 - 2(y^2 + z^2), so a quaternion that is not
  // quite unit still gives its rotation's yaw.
  const double w = attitude.w();
  const double x = attitude.x();
  const double y = attitude.y();
  const double z = attitude.z();
  return std::atan2(2.0 * (w * z + x * y), w * w + x * x - y * y - z * z);
}

namespace {

// Relative slack of the limit check: clamped commands may exceed a limit by rounding.
constexpr double kLimitSlack = 1e-9;

void check_rate(const char* field, double rate, double limit) {
  if (!std::isfinite(rate)) {
    throw CommandError(std::string(field) + " is not finite (" + std::to_string(rate) + ")");
  }
  if (!(std::abs(rate) <= limit * (1.0 + kLimitSlack))) {
    throw CommandError(std::string(field) + " " + std::to_string(rate) + " exceeds its limit " +
                       std::to_string(limit));
  }
}

}  // namespace

void check_command(const VehicleCommand& command, const RateLimits& limits) {
  check_rate("length_rate", command.length_rate, limits.length);
  check_rate("elevation_rate", command.elevation_rate, limits.elevation);
  check_rate("azimuth_rate", command.azimuth_rate, limits.azimuth);
  check_rate("yaw_rate", command.yaw_rate, limits.yaw);
  check_rate("gimbal_rate", command.gimbal_rate, limits.gimbal);
}

}  // namespace tava
