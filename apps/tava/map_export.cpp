// `tava map export --scenario S --field F --out F.npy`: a field as NPY with a JSON sidecar.
#include <spdlog/spdlog.h>

#include <filesystem>

#include "cli_common.hpp"
#include "tava/io/npy.hpp"
#include "tava/map/visibility_field.hpp"

namespace tava::cli {
namespace {

struct MapExportOptions {
  std::string scenario;
  std::string field;
  std::string out;
};

// The sidecar of "dir/name.npy" is "dir/name.json".
std::string sidecar_path(const std::string& npy_path) {
  return std::filesystem::path(npy_path).replace_extension(".json").string();
}

int run_map_export(const MapExportOptions& options) {
  const LoadedMap loaded = load_map(options.scenario);
  const GridGeometry& geometry = loaded.map.geometry();
  const std::vector<std::size_t> shape = {static_cast<std::size_t>(geometry.dims.x()),
                                          static_cast<std::size_t>(geometry.dims.y()),
                                          static_cast<std::size_t>(geometry.dims.z())};
  const FieldName field = field_names().at(options.field);
  std::string dtype;
  std::string units;
  double elapsed_ms = 0.0;
  if (field == FieldName::kOccupancy) {
    write_npy(options.out, loaded.map.occupancy(), shape);
    dtype = "uint8";
    units = "1 = occupied, 0 = free";
  } else {
    write_npy(options.out, compute_field(field, loaded, elapsed_ms).values, shape);
    dtype = "float32";
    units = field == FieldName::kDistance
                ? "metres from the voxel centre to the nearest occupied voxel centre"
                : "metres, mean free length of the isovist rays";
  }
  nlohmann::json sidecar = {
      {"field", options.field},
      {"scenario", loaded.scenario.name},
      {"origin", {geometry.origin.x(), geometry.origin.y(), geometry.origin.z()}},
      {"resolution", geometry.resolution},
      {"shape", shape},
      {"order", "C"},
      {"dtype", dtype},
      {"units", units},
      {"index", "[i][j][k] is the voxel whose centre is origin + ((i, j, k) + 0.5) * resolution"},
      {"compute_ms", elapsed_ms}};
  if (field == FieldName::kVisibility) {
    sidecar["rays"] = loaded.scenario.map.visibility.ray_count;
    sidecar["max_range"] = loaded.scenario.map.visibility.max_range;
    nlohmann::json directions = nlohmann::json::array();
    for (const Vec3& direction : sphere_directions(loaded.scenario.map.visibility.ray_count)) {
      directions.push_back({direction.x(), direction.y(), direction.z()});
    }
    sidecar["directions"] = directions;
  }
  write_json(sidecar, sidecar_path(options.out));
  spdlog::info("wrote {} ({} x {} x {}) and {}", options.out, shape[0], shape[1], shape[2],
               sidecar_path(options.out));
  return 0;
}

}  // namespace

void add_map_export(CLI::App& map_command, CommandList& commands) {
  auto options = std::make_shared<MapExportOptions>();
  CLI::App* command = map_command.add_subcommand("export", "write a field as NPY");
  command->add_option("--scenario", options->scenario, "scenario file (YAML)")->required();
  command->add_option("--field", options->field, "occupancy, distance or visibility")
      ->required()
      ->check(CLI::IsMember({"occupancy", "distance", "visibility"}));
  command->add_option("--out", options->out, "NPY file; its sidecar NAME.json goes beside it")
      ->required();
  commands.push_back({command, [options] { return run_map_export(*options); }});
}

}  // namespace tava::cli
