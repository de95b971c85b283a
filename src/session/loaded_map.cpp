#include "tava/session/loaded_map.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <utility>

#include "tava/core/stopwatch.hpp"
#include "tava/map/distance_field.hpp"
#include "tava/map/visibility_field.hpp"

namespace tava {

LoadedMap load_map(const std::string& scenario_path) {
  const auto start = std::chrono::steady_clock::now();
  Scenario scenario = load_scenario(scenario_path);
  const double load_ms = milliseconds_since(start);
  LoadedMap loaded = load_map(std::move(scenario));
  loaded.load_ms = load_ms;
  return loaded;
}

LoadedMap load_map(Scenario scenario) {
  LoadedMap loaded{std::move(scenario), {}, 0.0, 0.0};
  const GridGeometry geometry =
      make_grid_geometry(loaded.scenario.map.min_corner, loaded.scenario.map.max_corner,
                         loaded.scenario.map.resolution);
  spdlog::info("building the map of '{}': {} x {} x {} voxels at {} m", loaded.scenario.name,
               geometry.dims.x(), geometry.dims.y(), geometry.dims.z(), geometry.resolution);
  const auto start = std::chrono::steady_clock::now();
  loaded.map = build_map(loaded.scenario);
  loaded.build_ms = milliseconds_since(start);
  return loaded;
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

}  // namespace tava
