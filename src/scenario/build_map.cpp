// build_map: turning a parsed scenario into its voxel map, then checking what needs the map.
#include <cstdio>
#include <stdexcept>
#include <string>

#include "tava/core/error.hpp"
#include "tava/map/octomap_import.hpp"
#include "tava/map/point_cloud.hpp"
#include "tava/map/primitives.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava {
namespace {

std::string format_point(const Vec3& point) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.4g, %.4g, %.4g)", point.x(), point.y(), point.z());
  return text;
}

std::string object_key(std::size_t index) { return "map.objects[" + std::to_string(index) + "]"; }

// Reads a map file and fills its points or leaves with `id`, shifted by the file's offset. A
// reader's error keeps its own file:line and gains the scenario line that named the file.
void fill_from_file(const MapFileSource& file, const std::string& key, ObjectId id,
                    const std::string& scenario_source, VoxelMap& map) {
  try {
    if (file.format == "bt" || file.format == "ot") {
      std::vector<OccupiedCube> cubes = read_octomap(file.resolved_path);
      for (OccupiedCube& cube : cubes) {
        cube.center += file.offset;
      }
      rasterize_cubes(cubes, id, map);
    } else {
      std::vector<Vec3> points = read_point_cloud(file.resolved_path);
      for (Vec3& point : points) {
        point += file.offset;
      }
      rasterize_points(points, id, map);
    }
  } catch (const InputError& error) {
    throw InputError(scenario_source, file.line, "key '" + key + "': " + error.what());
  }
}

// A point where the robots must be able to be: inside the map and in free space.
void check_free_point(const VoxelMap& map, const Vec3& point, const std::string& what,
                      const std::string& key, const std::string& source, int line) {
  const GridGeometry& grid = map.geometry();
  const std::optional<Index3> voxel = grid.voxel_containing(point);
  if (!voxel) {
    throw InputError(source, line,
                     "key '" + key + "': " + what + " at " + format_point(point) +
                         " lies outside the map " + format_point(grid.origin) + " to " +
                         format_point(grid.max_corner()));
  }
  const ObjectId id = map.object_at(*voxel);
  if (id != kFreeSpace) {
    throw InputError(source, line,
                     "key '" + key + "': " + what + " at " + format_point(point) +
                         " lies inside obstacle '" + map.object(id).name + "' (" +
                         object_key(id - 1U) + "); it must be in free space");
  }
}

}  // namespace

VoxelMap build_map(const Scenario& scenario) {
  const MapSpec& spec = scenario.map;
  GridGeometry geometry;
  try {
    geometry = make_grid_geometry(spec.min_corner, spec.max_corner, spec.resolution);
  } catch (const std::invalid_argument& error) {
    throw InputError(scenario.source, "key 'map': " + std::string(error.what()));
  }
  VoxelMap map(geometry);
  for (std::size_t index = 0; index < spec.objects.size(); ++index) {
    const ObjectSpec& object = spec.objects[index];
    const ObjectId id = map.add_object(object.object);
    if (object.primitive) {
      rasterize(*object.primitive, id, map);
    } else if (object.file) {
      fill_from_file(*object.file, object_key(index) + ".file", id, scenario.source, map);
    }
  }
  check_free_point(map, scenario.ugv.reel_position(), "the tether reel (position + reel_offset)",
                   "ugv", scenario.source, scenario.ugv.line);
  for (std::size_t index = 0; index < scenario.tasks.size(); ++index) {
    const TaskSpec& task = scenario.tasks[index];
    check_free_point(map, task.point, "the point of task '" + task.name + "'",
                     "tasks[" + std::to_string(index) + "].point", scenario.source, task.line);
  }
  return map;
}

}  // namespace tava
