// `tava map info --scenario S`: what a scenario's map holds and how long its fields take.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include "cli_common.hpp"
#include "tava/core/angles.hpp"
#include "tava/map/inflation.hpp"
#include "tava/render/svg.hpp"

namespace tava::cli {
namespace {

struct MapInfoOptions {
  std::string scenario;
  std::string out;
};

int run_map_info(const MapInfoOptions& options) {
  const LoadedMap loaded = load_map(options.scenario);
  const VoxelMap& map = loaded.map;
  const GridGeometry& geometry = map.geometry();

  double distance_ms = 0.0;
  double visibility_ms = 0.0;
  const ScalarField distance = compute_field(FieldName::kDistance, loaded, distance_ms);
  auto start = std::chrono::steady_clock::now();
  const InflatedMask inflated = inflate_obstacles(loaded.map, distance, loaded.scenario.uav.radius);
  const double inflation_ms = milliseconds_since(start);
  const ScalarField visibility = compute_field(FieldName::kVisibility, loaded, visibility_ms);

  std::vector<std::size_t> voxels_per_object(map.object_count() + 1, 0);
  for (const ObjectId id : map.voxels()) ++voxels_per_object[id];

  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t index = 0; index < map.object_count(); ++index) {
    const MapObject& object = map.objects()[index];
    objects.push_back({{"name", object.name},
                       {"colour", to_hex(object.colour)},
                       {"tether_contact", object.tether_contact_allowed},
                       {"voxels", voxels_per_object[index + 1]}});
  }
  nlohmann::json tasks = nlohmann::json::array();
  for (const TaskSpec& task : loaded.scenario.tasks) {
    const Index3 voxel = *geometry.voxel_containing(task.point);
    tasks.push_back({{"name", task.name},
                     {"affordance", task.affordance},
                     {"point", json_of(task.point)},
                     {"heading_deg", rad_to_deg(task.heading)},
                     {"distance_to_obstacle_m", distance.at(voxel)},
                     {"visibility_m", visibility.at(voxel)}});
  }
  const std::size_t voxel_count = geometry.voxel_count();
  const std::size_t occupied = voxel_count - voxels_per_object[kFreeSpace];
  const double occupied_fraction = static_cast<double>(occupied) / static_cast<double>(voxel_count);
  const double inflated_fraction =
      static_cast<double>(inflated.blocked_count()) / static_cast<double>(voxel_count);

  const nlohmann::json result = {
      {"scenario", loaded.scenario.name},
      {"source", loaded.scenario.source},
      {"dims", {geometry.dims.x(), geometry.dims.y(), geometry.dims.z()}},
      {"resolution", geometry.resolution},
      {"origin", json_of(geometry.origin)},
      {"bounds", {{"min", json_of(geometry.origin)}, {"max", json_of(geometry.max_corner())}}},
      {"voxels", voxel_count},
      {"occupied_voxels", occupied},
      {"occupied_fraction", occupied_fraction},
      {"uav_radius", loaded.scenario.uav.radius},
      {"inflated_fraction", inflated_fraction},
      {"objects", objects},
      {"reel", json_of(loaded.scenario.ugv.reel_position())},
      {"ugv",
       {{"position", json_of(loaded.scenario.ugv.start.position)},
        {"yaw_deg", rad_to_deg(loaded.scenario.ugv.start.yaw)}}},
      {"tasks", tasks},
      {"timings_ms",
       {{"load_scenario", loaded.load_ms},
        {"build_map", loaded.build_ms},
        {"distance_field", distance_ms},
        {"inflation", inflation_ms},
        {"visibility_field", visibility_ms}}}};
  write_json(result, options.out);

  spdlog::info("{}: {} x {} x {} voxels at {} m, {:.2f} % occupied, {:.2f} % inflated by {} m",
               loaded.scenario.name, geometry.dims.x(), geometry.dims.y(), geometry.dims.z(),
               geometry.resolution, 100.0 * occupied_fraction, 100.0 * inflated_fraction,
               loaded.scenario.uav.radius);
  spdlog::info("{} objects, {} tasks; fields: distance {:.1f} ms, visibility {:.1f} ms",
               map.object_count(), loaded.scenario.tasks.size(), distance_ms, visibility_ms);
  return 0;
}

}  // namespace

void add_map_info(CLI::App& map_command, CommandList& commands) {
  auto options = std::make_shared<MapInfoOptions>();
  CLI::App* command = map_command.add_subcommand("info", "dimensions, objects, field timings");
  command->add_option("--scenario", options->scenario, "scenario file (YAML)")->required();
  command->add_option("--out", options->out, "JSON result file (default: stdout)");
  commands.push_back({command, [options] { return run_map_info(*options); }});
}

}  // namespace tava::cli
