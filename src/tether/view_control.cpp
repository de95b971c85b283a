#include "tava/tether/view_control.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tava/core/angles.hpp"

namespace tava {

ViewAngles view_towards(const Vec3& camera, const Vec3& target) {
  const Vec3 offset = target - camera;
  const double horizontal = std::hypot(offset.x(), offset.y());
  ViewAngles view;
  view.yaw = horizontal == 0.0 ? 0.0 : std::atan2(offset.y(), offset.x());
  view.gimbal_pitch = std::atan2(offset.z(), horizontal);
  return view;
}

ViewRateCommand view_control(const ViewAngles& measured, const Vec3& camera, const Vec3& target,
                             const ViewControlConfig& config, const RateLimits& limits) {
  if (!std::isfinite(measured.yaw) || !std::isfinite(measured.gimbal_pitch) ||
      !camera.allFinite() || !target.allFinite()) {
    throw std::invalid_argument("view_control: inputs must be finite");
  }
  if (!std::isfinite(limits.yaw) || limits.yaw < 0.0 || !std::isfinite(limits.gimbal) ||
      limits.gimbal < 0.0) {
    throw std::invalid_argument("view_control: yaw and gimbal limits must be finite, >= 0");
  }
  const ViewAngles wanted = view_towards(camera, target);
  const Vec3 offset = target - camera;
  const bool yaw_defined = std::hypot(offset.x(), offset.y()) >= config.min_horizontal_distance;
  const double yaw_error = yaw_defined ? angle_difference(wanted.yaw, measured.yaw) : 0.0;
  const double pitch_error = wanted.gimbal_pitch - measured.gimbal_pitch;
  ViewRateCommand command;
  command.yaw_rate = std::clamp(config.yaw_gain * yaw_error, -limits.yaw, limits.yaw);
  command.gimbal_rate = std::clamp(config.pitch_gain * pitch_error, -limits.gimbal, limits.gimbal);
  command.on_target = std::abs(yaw_error) <= config.yaw_tolerance &&
                      std::abs(pitch_error) <= config.pitch_tolerance;
  return command;
}

}  // namespace tava
