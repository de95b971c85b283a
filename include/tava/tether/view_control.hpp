// View control: camera yaw and gimbal pitch kept on the task point ([Fotokite: point-at-target view
// control]). Roll stays level: it is never actuated, so the video stays upright.
#pragma once

#include "tava/core/rate_limits.hpp"
#include "tava/core/types.hpp"

namespace tava {

struct ViewAngles {
  double yaw = 0.0;           // camera heading, world frame, counter-clockwise from +x, rad
  double gimbal_pitch = 0.0;  // rad, positive up; looking down is negative
};

// The yaw and pitch that point a camera at `camera` towards `target`: yaw = atan2(dy, dx),
// pitch = atan2(dz, hypot(dx, dy)) for d = target - camera. Straight above or below the
// target (or at it) the yaw is undefined and returned as 0.
ViewAngles view_towards(const Vec3& camera, const Vec3& target);

struct ViewControlConfig {
  double yaw_gain = 0.4;         // (rad/s) per rad, the Fotokite code's
  double pitch_gain = 0.2;       // likewise for the gimbal
  double yaw_tolerance = 0.1;    // rad: within it the view counts as on target
  double pitch_tolerance = 0.1;  // rad
  // m: with the target less than this far off the camera's vertical, any yaw sees it (the
  // camera looks straight up or down), so yaw is not commanded and counts as on target.
  double min_horizontal_distance = 1e-3;
};

struct ViewRateCommand {
  double yaw_rate = 0.0;     // rad/s, clamped to the yaw limit
  double gimbal_rate = 0.0;  // rad/s, clamped to the gimbal limit
  bool on_target = false;    // both errors within tolerance
};

// P control of yaw (unwrapped error) and gimbal pitch toward the view of `target`. Throws
// std::invalid_argument on non-finite inputs or a negative or non-finite yaw or gimbal limit.
ViewRateCommand view_control(const ViewAngles& measured, const Vec3& camera, const Vec3& target,
                             const ViewControlConfig& config, const RateLimits& limits);

}  // namespace tava
