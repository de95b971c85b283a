// What the subcommands share: loading a scenario's map, writing results, exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "tava/core/stopwatch.hpp"
#include "tava/map/scalar_field.hpp"
#include "tava/map/voxel_map.hpp"
#include "tava/render/map_picture.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava::cli {

// A command line that parsed but asks for something impossible (exit code 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A subcommand and what it does once its options are parsed; returns the exit code.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};
using CommandList = std::vector<Command>;

// Each subcommand file registers itself under its parent.
void add_map_info(CLI::App& map_command, CommandList& commands);
void add_map_export(CLI::App& map_command, CommandList& commands);
void add_map_render(CLI::App& map_command, CommandList& commands);
void add_cluster(CLI::App& app, CommandList& commands);
void add_study_simulate(CLI::App& study_command, CommandList& commands);
void add_study_analyze(CLI::App& study_command, CommandList& commands);
void add_viewpoints(CLI::App& app, CommandList& commands);
void add_tether_contacts(CLI::App& tether_command, CommandList& commands);
void add_fly(CLI::App& app, CommandList& commands);
void add_plan(CLI::App& app, CommandList& commands);
void add_assist(CLI::App& app, CommandList& commands);

// A scenario with its map built, and how long each step took.
struct LoadedMap {
  Scenario scenario;
  VoxelMap map;
  double load_ms = 0.0;
  double build_ms = 0.0;
};
LoadedMap load_map(const std::string& scenario_path);

// The fields `tava map` offers.
enum class FieldName { kOccupancy, kDistance, kVisibility };
const std::map<std::string, FieldName>& field_names();

// Computes a distance or visibility field with the scenario's settings, logging progress;
// `elapsed_ms` receives the time it took.
ScalarField compute_field(FieldName field, const LoadedMap& loaded, double& elapsed_ms);

// Writes `text` to `out_path`, or to stdout when the path is empty; UsageError (exit 2) when it
// cannot: the command line named a file that cannot be written.
void write_text(const std::string& text, const std::string& out_path);

// A point or vector as a JSON array [x, y, z].
nlohmann::json json_of(const Vec3& v);

// Writes `result` as indented JSON to `out_path`, or to stdout when the path is empty.
void write_json(const nlohmann::json& result, const std::string& out_path);

// The UGV, reel and tasks of a scenario, for pictures.
MapMarkers markers_of(const Scenario& scenario);

}  // namespace tava::cli
