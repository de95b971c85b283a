#include "tava/tether/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "tava/core/angles.hpp"

namespace tava {
namespace {

void check_limit(double limit, const char* name) {
  if (!std::isfinite(limit) || limit < 0.0) {
    throw std::invalid_argument(std::string("rate limit '") + name +
                                "' must be finite and non-negative");
  }
}

void check_limits(const RateLimits& limits) {
  check_limit(limits.length, "length");
  check_limit(limits.elevation, "elevation");
  check_limit(limits.azimuth, "azimuth");
}

}  // namespace

PositionPrimitive::PositionPrimitive(const PositionControlConfig& config, const RateLimits& limits)
    : config_(config), limits_(limits) {
  check_limits(limits_);
}

void PositionPrimitive::reset() {
  for (int loop = 0; loop < 3; ++loop) {
    integral_[loop] = 0.0;
    last_error_[loop] = 0.0;
    has_last_[loop] = false;
  }
}

TetherRateCommand PositionPrimitive::update(const TetherCoordinates& desired,
                                            const TetherCoordinates& measured, double dt) {
  if (!std::isfinite(dt) || dt <= 0.0) {
    throw std::invalid_argument("PositionPrimitive::update: dt must be finite and positive");
  }
  if (!desired.finite() || !measured.finite()) {
    throw std::invalid_argument("PositionPrimitive::update: coordinates must be finite");
  }
  const double error[3] = {desired.length - measured.length, desired.elevation - measured.elevation,
                           angle_difference(desired.azimuth, measured.azimuth)};
  const PidGains* gains[3] = {&config_.length, &config_.elevation, &config_.azimuth};
  const double limit[3] = {limits_.length, limits_.elevation, limits_.azimuth};
  // Straight above or below the anchor every azimuth names the same place.
  const bool azimuth_defined = std::abs(std::cos(measured.elevation)) >= config_.zenith_cos &&
                               std::abs(std::cos(desired.elevation)) >= config_.zenith_cos;
  double output[3] = {0.0, 0.0, 0.0};
  for (int loop = 0; loop < 3; ++loop) {
    if (loop == 2 && !azimuth_defined) {
      integral_[loop] = 0.0;
      has_last_[loop] = false;
      continue;
    }
    const double derivative = has_last_[loop] ? (error[loop] - last_error_[loop]) / dt : 0.0;
    const double integral = std::clamp(integral_[loop] + error[loop] * dt, -config_.integral_limit,
                                       config_.integral_limit);
    const double raw = gains[loop]->proportional * error[loop] + gains[loop]->integral * integral +
                       gains[loop]->derivative * derivative;
    output[loop] = std::clamp(raw, -limit[loop], limit[loop]);
    // Conditional integration: while saturated, keep integrating only errors that pull the
    // output back out of saturation.
    const bool saturated = output[loop] != raw;
    if (!saturated || error[loop] * raw < 0.0) {
      integral_[loop] = integral;
    }
    last_error_[loop] = error[loop];
    has_last_[loop] = true;
  }
  return {output[0], output[1], output[2]};
}

TetherRateCommand scale_into_limits(const TetherRateCommand& rates, const RateLimits& limits) {
  const double value[3] = {rates.length_rate, rates.elevation_rate, rates.azimuth_rate};
  const double limit[3] = {limits.length, limits.elevation, limits.azimuth};
  double factor = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double magnitude = std::abs(value[axis]);
    if (magnitude > limit[axis]) {
      factor = std::min(factor, limit[axis] / magnitude);
    }
  }
  return {rates.length_rate * factor, rates.elevation_rate * factor, rates.azimuth_rate * factor};
}

VelocityCommand velocity_command(const TetherCoordinates& effective, const Vec3& position,
                                 const Vec3& target, const VelocityControlConfig& config,
                                 const RateLimits& limits) {
  check_limits(limits);
  if (!effective.finite() || !position.allFinite() || !target.allFinite()) {
    throw std::invalid_argument("velocity_command: inputs must be finite");
  }
  VelocityCommand command;
  const TetherJacobianInverse inverse = inverse_tether_jacobian(effective);
  if (inverse.singular() ||
      std::numbers::pi / 2.0 - std::abs(effective.elevation) < config.singularity_cone) {
    command.in_cone = true;
    return command;
  }
  const Vec3 offset = target - position;
  const double distance = offset.norm();
  if (distance == 0.0) {
    return command;  // there: nothing to do
  }
  double speed = config.speed;
  if (config.slow_down_radius > 0.0 && distance < config.slow_down_radius) {
    speed *= distance / config.slow_down_radius;
  }
  const Vec3 rates = inverse.matrix * (speed / distance * offset);
  command.rates = scale_into_limits({rates.x(), rates.y(), rates.z()}, limits);
  return command;
}

}  // namespace tava
