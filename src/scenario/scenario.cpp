#include "tava/scenario/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>

#include "scenario/map_spec_reader.hpp"
#include "scenario/risk_config_reader.hpp"
#include "scenario/yaml_document.hpp"
#include "scenario/yaml_reader.hpp"
#include "tava/core/angles.hpp"
#include "tava/core/error.hpp"
#include "tava/io/file_bytes.hpp"

namespace tava {
namespace {

constexpr std::array<const char*, 4> kAffordances = {"reachability", "passability",
                                                     "manipulability", "traversability"};

UgvSpec read_ugv(const YamlReader& ugv) {
  ugv.expect_keys({"position", "yaw_deg", "reel_offset"});
  UgvSpec spec;
  spec.line = ugv.line();
  spec.start.position = ugv.required("position").vec3();
  spec.start.yaw = deg_to_rad(ugv.optional_or("yaw_deg", 0.0, std::mem_fn(&YamlReader::number)));
  spec.reel_offset =
      ugv.optional_or("reel_offset", spec.reel_offset, std::mem_fn(&YamlReader::vec3));
  return spec;
}

UavSpec read_uav(const YamlReader& uav) {
  uav.expect_keys({"radius", "body_radius", "tether_margin", "wrap_margin", "approach_wrap_margin",
                   "edge_end_margin", "level_edge_contacts", "max_tether_length",
                   "max_elevation_rate", "max_azimuth_rate", "max_yaw_rate", "max_gimbal_rate",
                   "max_reel_rate", "hover_height"});
  const auto positive = std::mem_fn(&YamlReader::positive_number);
  UavSpec spec;
  spec.radius =
      uav.optional_or("radius", spec.radius, std::mem_fn(&YamlReader::non_negative_number));
  spec.body_radius = std::min(spec.body_radius, spec.radius);
  if (const std::optional<YamlReader> body = uav.optional("body_radius")) {
    spec.body_radius = body->positive_number();
    if (spec.body_radius > spec.radius) {
      body->fail(
          fmt::format("must not exceed radius ({} m): the flight tolerance includes the airframe",
                      spec.radius));
    }
  }
  spec.max_tether_length = uav.optional_or("max_tether_length", spec.max_tether_length, positive);
  spec.tether_margin = uav.optional_or("tether_margin", spec.tether_margin,
                                       std::mem_fn(&YamlReader::non_negative_number));
  spec.wrap_margin = uav.optional_or("wrap_margin", spec.wrap_margin,
                                     std::mem_fn(&YamlReader::non_negative_number));
  spec.approach_wrap_margin = std::min(spec.approach_wrap_margin, spec.wrap_margin);
  if (const std::optional<YamlReader> approach = uav.optional("approach_wrap_margin")) {
    spec.approach_wrap_margin = approach->non_negative_number();
    if (spec.approach_wrap_margin > spec.wrap_margin) {
      approach->fail(fmt::format("must not exceed wrap_margin ({} m)", spec.wrap_margin));
    }
  }
  spec.edge_end_margin = uav.optional_or("edge_end_margin", spec.edge_end_margin,
                                         std::mem_fn(&YamlReader::non_negative_number));
  spec.level_edge_contacts = uav.optional_or("level_edge_contacts", spec.level_edge_contacts,
                                             std::mem_fn(&YamlReader::boolean));
  spec.max_elevation_rate =
      uav.optional_or("max_elevation_rate", spec.max_elevation_rate, positive);
  spec.max_azimuth_rate = uav.optional_or("max_azimuth_rate", spec.max_azimuth_rate, positive);
  spec.max_yaw_rate = uav.optional_or("max_yaw_rate", spec.max_yaw_rate, positive);
  spec.max_gimbal_rate = uav.optional_or("max_gimbal_rate", spec.max_gimbal_rate, positive);
  spec.max_reel_rate = uav.optional_or("max_reel_rate", spec.max_reel_rate, positive);
  spec.hover_height = uav.optional_or("hover_height", spec.hover_height, positive);
  return spec;
}

TaskSpec read_task(const YamlReader& entry) {
  entry.expect_keys({"name", "affordance", "point", "heading_deg"});
  TaskSpec task;
  task.line = entry.line();
  task.name = entry.required("name").text();
  const YamlReader affordance = entry.required("affordance");
  task.affordance = affordance.text();
  if (std::find(kAffordances.begin(), kAffordances.end(), task.affordance) == kAffordances.end()) {
    affordance.fail(
        "must be one of reachability, passability, manipulability or traversability, "
        "got '" +
        task.affordance + "'");
  }
  task.point = entry.required("point").vec3();
  task.heading =
      deg_to_rad(entry.optional_or("heading_deg", 0.0, std::mem_fn(&YamlReader::number)));
  return task;
}

std::vector<TaskSpec> read_tasks(const YamlReader& tasks) {
  std::vector<TaskSpec> specs;
  std::map<std::string, std::size_t> index_of_name;
  for (const YamlReader& entry : tasks.items()) {
    specs.push_back(read_task(entry));
    const auto [earlier, inserted] = index_of_name.emplace(specs.back().name, specs.size() - 1);
    if (!inserted) {
      entry.required("name").fail("'" + specs.back().name + "' already names tasks[" +
                                  std::to_string(earlier->second) + "] (line " +
                                  std::to_string(specs[earlier->second].line) +
                                  "); task names must be unique");
    }
  }
  return specs;
}

}  // namespace

const TaskSpec* Scenario::find_task(const std::string& task_name) const {
  const auto found = std::find_if(tasks.begin(), tasks.end(),
                                  [&](const TaskSpec& task) { return task.name == task_name; });
  return found == tasks.end() ? nullptr : &*found;
}

Scenario parse_scenario(const std::string& text, const std::string& source) {
  const YAML::Node document = load_yaml_document(text, source);
  if (document.IsNull()) {
    throw InputError(source, 1,
                     "the file holds no scenario; it needs at least the keys name, map and ugv "
                     "(see docs/formats.md, \"Scenario files\")");
  }
  const YamlReader root(document, source);
  root.expect_keys({"name", "map", "ugv", "uav", "tasks", "viewpoint_study", "risk"});
  Scenario scenario;
  scenario.source = source;
  scenario.name = root.required("name").text();
  const std::string folder = std::filesystem::path(source).parent_path().string();
  scenario.map = read_map_spec(root.required("map"), folder);
  scenario.ugv = read_ugv(root.required("ugv"));
  if (const auto uav = root.optional("uav")) {
    scenario.uav = read_uav(*uav);
  }
  if (const auto tasks = root.optional("tasks")) {
    scenario.tasks = read_tasks(*tasks);
  }
  if (const auto study = root.optional("viewpoint_study")) {
    study->expect_keys({"viewpoints", "trials"});
    scenario.viewpoint_study = ViewpointStudySpec{
        resolve_scenario_path(folder, study->required("viewpoints").text()),
        resolve_scenario_path(folder, study->required("trials").text()), study->line()};
  }
  if (const auto risk = root.optional("risk")) {
    scenario.risk = read_risk_config(*risk);
  }
  return scenario;
}

Scenario load_scenario(const std::string& path) {
  return parse_scenario(read_file_bytes(path, YamlLimits{}.max_bytes), path);
}

}  // namespace tava
