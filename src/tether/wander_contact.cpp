#include "tava/tether/wander_contact.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "tava/map/ray_cast.hpp"

namespace tava {

std::optional<WanderContact> wander_contact(const VoxelMap& map, const Vec3& anchor,
                                            const Vec3& end, const WanderContactConfig& config,
                                            const ContactPlannerConfig& contacts) {
  const Vec3 along = end - anchor;
  const double length = along.norm();
  if (!(length > config.min_anchor_distance) || config.directions <= 0 || !(config.radius > 0.0) ||
      !line_of_sight(map, anchor, end).clear) {
    return std::nullopt;
  }
  const Vec3 axis = along / length;
  const Vec3 first = axis.unitOrthogonal();
  const Vec3 second = axis.cross(first);
  std::optional<WanderContact> nearest;
  for (int way = 0; way < config.directions; ++way) {
    const double angle = 2.0 * std::numbers::pi * way / config.directions;
    const Vec3 toward = std::cos(angle) * first + std::sin(angle) * second;
    const Vec3 moved = end + config.radius * toward;
    const std::optional<Index3> voxel = map.geometry().voxel_containing(moved);
    if (!voxel || map.occupied(*voxel) || line_of_sight(map, anchor, moved).clear) {
      continue;  // outside the map or inside an obstacle is a collision, not a wrap
    }
    const GrazingContact grazing = find_grazing_contact(
        map, anchor, end, moved, contacts.graze_tolerance, contacts.contact_offset);
    if (grazing.object == kFreeSpace ||
        (grazing.point - anchor).norm() < config.min_anchor_distance) {
      continue;
    }
    const double needed = (grazing.clear_configuration - end).norm();
    if (!nearest || needed < nearest->wander_needed) {
      nearest = WanderContact{grazing.point, grazing.object, toward, needed};
    }
  }
  return nearest;
}

WanderContactLookup wander_contact_lookup(const VoxelMap& map, const WanderContactConfig& config,
                                          const ContactPlannerConfig& contacts) {
  return [&map, config, contacts](const PlannedWaypoint& waypoint) {
    return wander_contact(map, waypoint.active().point, waypoint.position, config, contacts);
  };
}

}  // namespace tava
