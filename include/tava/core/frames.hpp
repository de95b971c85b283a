// Planar poses and the task frame (docs/architecture.md).
#pragma once

#include "tava/core/types.hpp"

namespace tava {

// A ground vehicle's pose: position in the world frame and heading (yaw about +z).
struct PlanarPose {
  Vec3 position = Vec3::Zero();
  double yaw = 0.0;  // radians, counter-clockwise from +x

  // Maps a point given in this pose's body frame (x forward, y left, z up) to the world.
  Vec3 to_world(const Vec3& body_point) const;
};

// The frame a viewpoint study is expressed in: origin at the task point, +x along the task
// heading (where the primary robot acts), z up. "Front" is +x, "back" -x, "left" +y.
class TaskFrame {
 public:
  TaskFrame(const Vec3& origin, double heading);

  const Vec3& origin() const { return origin_; }
  double heading() const { return heading_; }

  Vec3 to_task(const Vec3& world_point) const;
  Vec3 to_world(const Vec3& task_point) const;

 private:
  Vec3 origin_;
  double heading_;
  Mat3 world_from_task_;
};

// Rotation about +z by `yaw` radians.
Mat3 yaw_rotation(double yaw);

}  // namespace tava
