// What the subcommands share: registering themselves, writing results.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "tava/core/error.hpp"
#include "tava/core/stopwatch.hpp"
#include "tava/render/map_picture.hpp"
#include "tava/session/json_of.hpp"
#include "tava/session/loaded_map.hpp"

namespace tava::cli {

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

// The fields `tava map` offers, by their names on the command line.
const std::map<std::string, FieldName>& field_names();

// Writes `text` to `out_path`, or to stdout when the path is empty; UsageError (exit 2) when it
// cannot: the command line named a file that cannot be written.
void write_text(const std::string& text, const std::string& out_path);

// Writes `result` as indented JSON to `out_path`, or to stdout when the path is empty.
void write_json(const nlohmann::json& result, const std::string& out_path);

// The UGV, reel and tasks of a scenario, for pictures.
MapMarkers markers_of(const Scenario& scenario);

}  // namespace tava::cli
