#include "cli_common.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <fstream>
#include <iostream>

#include "tava/map/distance_field.hpp"
#include "tava/map/visibility_field.hpp"

namespace tava::cli {

LoadedMap load_map(const std::string& scenario_path) {
  auto start = std::chrono::steady_clock::now();
  LoadedMap loaded{load_scenario(scenario_path), {}, 0.0, 0.0};
  loaded.load_ms = milliseconds_since(start);
  const GridGeometry geometry =
      make_grid_geometry(loaded.scenario.map.min_corner, loaded.scenario.map.max_corner,
                         loaded.scenario.map.resolution);
  spdlog::info("building the map of '{}': {} x {} x {} voxels at {} m", loaded.scenario.name,
               geometry.dims.x(), geometry.dims.y(), geometry.dims.z(), geometry.resolution);
  start = std::chrono::steady_clock::now();
  loaded.map = build_map(loaded.scenario);
  loaded.build_ms = milliseconds_since(start);
  return loaded;
}

const std::map<std::string, FieldName>& field_names() {
  static const std::map<std::string, FieldName> kNames = {{"occupancy", FieldName::kOccupancy},
                                                          {"distance", FieldName::kDistance},
                                                          {"visibility", FieldName::kVisibility}};
  return kNames;
}

ScalarField compute_field(FieldName field, const LoadedMap& loaded, double& elapsed_ms) {
  const auto start = std::chrono::steady_clock::now();
  ScalarField result;
  if (field == FieldName::kDistance) {
    spdlog::info("computing the distance field");
    result = compute_distance_field(loaded.map);
  } else if (field == FieldName::kVisibility) {
    const VisibilityConfig& config = loaded.scenario.map.visibility;
    spdlog::info("computing the visibility field: {} voxels, {} rays each, range {} m",
                 loaded.map.geometry().voxel_count() - loaded.map.occupied_count(),
                 config.ray_count, config.max_range);
    result = compute_visibility_field(loaded.map, config);
  } else {
    const std::vector<std::uint8_t> occupancy = loaded.map.occupancy();
    result = {loaded.map.geometry(), std::vector<float>(occupancy.begin(), occupancy.end())};
  }
  elapsed_ms = milliseconds_since(start);
  spdlog::info("done in {:.1f} ms", elapsed_ms);
  return result;
}

void write_text(const std::string& text, const std::string& out_path) {
  if (out_path.empty()) {
    std::cout << text;
    return;
  }
  std::ofstream out(out_path, std::ios::trunc | std::ios::binary);
  out << text;
  if (!out) {
    throw UsageError(out_path + ": cannot write");
  }
}

nlohmann::json json_of(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

void write_json(const nlohmann::json& result, const std::string& out_path) {
  write_text(result.dump(2) + "\n", out_path);
}

MapMarkers markers_of(const Scenario& scenario) {
  MapMarkers markers;
  markers.ugv = scenario.ugv.start;
  markers.reel = scenario.ugv.reel_position();
  for (const TaskSpec& task : scenario.tasks) {
    markers.tasks.push_back({task.name, task.point, task.heading});
  }
  return markers;
}

}  // namespace tava::cli
