// `tava map render --scenario S --out F.svg [--field distance|visibility --z H]`.
#include <spdlog/spdlog.h>

#include <stdexcept>

#include "cli_common.hpp"

namespace tava::cli {
namespace {

struct MapRenderOptions {
  std::string scenario;
  std::string out;
  std::string field;
  double z = 0.0;
  bool z_given = false;
};

int run_map_render(const MapRenderOptions& options) {
  const LoadedMap loaded = load_map(options.scenario);
  const MapMarkers markers = markers_of(loaded.scenario);
  const MapPictureConfig config{960.0, loaded.scenario.name};
  std::string svg;
  if (options.field.empty()) {
    if (options.z_given) {
      throw UsageError("--z only applies with --field distance|visibility");
    }
    svg = render_map_top_down(loaded.map, markers, config);
  } else {
    if (!options.z_given) {
      throw UsageError("--field needs --z HEIGHT, the slice's height in metres");
    }
    const FieldName field = field_names().at(options.field);
    double elapsed_ms = 0.0;
    const ScalarField values = compute_field(field, loaded, elapsed_ms);
    const std::string label =
        field == FieldName::kDistance ? "distance to obstacles (m)" : "mean isovist length (m)";
    try {
      svg = render_field_slice(loaded.map, values, options.z, label, markers, config);
    } catch (const std::invalid_argument& error) {
      throw UsageError(error.what());
    }
  }
  write_text(svg, options.out);
  spdlog::info("wrote {}", options.out);
  return 0;
}

}  // namespace

void add_map_render(CLI::App& map_command, CommandList& commands) {
  auto options = std::make_shared<MapRenderOptions>();
  CLI::App* command = map_command.add_subcommand("render", "draw the map top-down as SVG");
  command->add_option("--scenario", options->scenario, "scenario file (YAML)")->required();
  command->add_option("--out", options->out, "SVG file")->required();
  command->add_option("--field", options->field, "draw a slice of distance or visibility")
      ->check(CLI::IsMember({"distance", "visibility"}));
  command->add_option_function<double>(
      "--z",
      [options](double z) {
        options->z = z;
        options->z_given = true;
      },
      "height of the slice, metres");
  commands.push_back({command, [options] { return run_map_render(*options); }});
}

}  // namespace tava::cli
