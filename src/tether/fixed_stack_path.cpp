#include "tava/tether/contact_planner.hpp"

namespace tava {

std::vector<PlannedWaypoint> waypoints_with_stack(const ContactStack& stack,
                                                  const std::vector<Vec3>& positions) {
  std::vector<PlannedWaypoint> path;
  path.reserve(positions.size());
  for (const Vec3& position : positions) {
    PlannedWaypoint waypoint;
    waypoint.position = position;
    waypoint.stack = stack.entries();
    waypoint.static_length = stack.static_length();
    waypoint.effective_length = (position - stack.active().point).norm();
    path.push_back(waypoint);
  }
  return path;
}

}  // namespace tava
