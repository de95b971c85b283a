#include "tava/core/frames.hpp"

#include <cmath>

namespace tava {

Mat3 yaw_rotation(double yaw) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  Mat3 rotation;
  rotation << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return rotation;
}

Vec3 PlanarPose::to_world(const Vec3& body_point) const {
  return position + yaw_rotation(yaw) * body_point;
}

TaskFrame::TaskFrame(const Vec3& origin, double heading)
    : origin_(origin), heading_(heading), world_from_task_(yaw_rotation(heading)) {}

Vec3 TaskFrame::to_task(const Vec3& world_point) const {
  return world_from_task_.transpose() * (world_point - origin_);
}

Vec3 TaskFrame::to_world(const Vec3& task_point) const {
  return origin_ + world_from_task_ * task_point;
}

}  // namespace tava
