#include "tava/session/checked_path.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "tava/core/error.hpp"
#include "tava/core/point_text.hpp"
#include "tava/core/stopwatch.hpp"
#include "tava/map/distance_field.hpp"
#include "tava/map/ray_cast.hpp"

namespace tava {
namespace {

// The name of the occupied voxel nearest `point` (cube distance) within `reach` metres, for
// messages about the inflated map: whatever made a voxel blocked lies within the UAV's radius
// of its centre.
std::string nearest_object(const VoxelMap& map, const Vec3& point, double reach) {
  const GridGeometry& grid = map.geometry();
  const Vec3 low = point - Vec3::Constant(reach);
  const Vec3 high = point + Vec3::Constant(reach);
  Index3 first;
  Index3 last;
  for (int axis = 0; axis < 3; ++axis) {
    const auto voxel_at = [&](double x) {
      return static_cast<int>(std::clamp(std::floor((x - grid.origin[axis]) / grid.resolution), 0.0,
                                         static_cast<double>(grid.dims[axis] - 1)));
    };
    first[axis] = voxel_at(low[axis]);
    last[axis] = voxel_at(high[axis]);
  }
  double best = std::numeric_limits<double>::infinity();
  ObjectId best_object = kFreeSpace;
  for (int i = first.x(); i <= last.x(); ++i) {
    for (int j = first.y(); j <= last.y(); ++j) {
      for (int k = first.z(); k <= last.z(); ++k) {
        const ObjectId object = map.object_at(Index3(i, j, k));
        if (object == kFreeSpace) continue;
        const Vec3 cube_low = grid.origin + Vec3(i, j, k) * grid.resolution;
        const Vec3 cube_high = cube_low + Vec3::Constant(grid.resolution);
        const double distance = (point - point.cwiseMax(cube_low).cwiseMin(cube_high)).norm();
        if (distance < best) {
          best = distance;
          best_object = object;
        }
      }
    }
  }
  return best_object == kFreeSpace ? std::string("an obstacle")
                                   : "'" + map.object(best_object).name + "'";
}

}  // namespace

void check_path(const LoadedMap& loaded, const InflatedMask& inflated, const PathFile& path,
                const std::string& source) {
  const VoxelMap& map = loaded.map;
  const GridGeometry& grid = map.geometry();
  const double radius = loaded.scenario.uav.radius;
  // What blocked a voxel lies within the radius of its centre, so of any point in it within
  // the radius plus a voxel's diagonal.
  const double reach = radius + std::sqrt(3.0) * grid.resolution;
  const Vec3 reel = loaded.scenario.ugv.reel_position();
  const VoxelMap blocked = inflated_voxel_map(inflated);
  // Waypoint by waypoint, so the first line that breaks a rule is the one reported.
  for (std::size_t index = 0; index < path.waypoints.size(); ++index) {
    const Vec3& waypoint = path.waypoints[index];
    const int line = path.lines[index];
    if (!grid.contains_point(waypoint)) {
      throw InputError(
          source, line,
          fmt::format("waypoint {} lies outside the map {} to {}", describe_point(waypoint),
                      describe_point(grid.origin), describe_point(grid.max_corner())));
    }
    if (inflated.blocked[grid.index(*grid.voxel_containing(waypoint))] != 0) {
      throw InputError(
          source, line,
          fmt::format("waypoint {} is within the UAV's radius ({} m) of {}",
                      describe_point(waypoint), radius, nearest_object(map, waypoint, reach)));
    }
    if (index == 0) {
      if (const LineOfSight takeoff = line_of_sight(map, reel, waypoint); !takeoff) {
        throw InputError(
            source, line,
            fmt::format("the reel {} does not see the first waypoint: the UAV takes off from "
                        "the reel straight to it, and '{}' is in the way at {}",
                        describe_point(reel), map.object(takeoff.blocker.object).name,
                        describe_point(takeoff.blocker.point)));
      }
      continue;
    }
    if (const LineOfSight flight = line_of_sight(blocked, path.waypoints[index - 1], waypoint);
        !flight) {
      throw InputError(
          source, line,
          fmt::format("the straight flight from the previous waypoint (line {}) to {} passes "
                      "within the UAV's radius ({} m) of {} at {}",
                      path.lines[index - 1], describe_point(waypoint), radius,
                      nearest_object(map, flight.blocker.point, reach),
                      describe_point(flight.blocker.point)));
    }
  }
}

CheckedPath load_checked_path(const LoadedMap& loaded, const std::string& path_file) {
  auto start = std::chrono::steady_clock::now();
  PathFile path = read_path(path_file);
  const double read_ms = milliseconds_since(start);
  start = std::chrono::steady_clock::now();
  const InflatedMask inflated =
      inflate_obstacles(loaded.map, compute_distance_field(loaded.map), loaded.scenario.uav.radius);
  check_path(loaded, inflated, path, path_file);
  return {path_file, std::move(path.waypoints), std::move(path.lines), read_ms,
          milliseconds_since(start)};
}

}  // namespace tava
