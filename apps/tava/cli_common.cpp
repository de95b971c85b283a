#include "cli_common.hpp"

#include <fstream>
#include <iostream>

namespace tava::cli {

const std::map<std::string, FieldName>& field_names() {
  static const std::map<std::string, FieldName> kNames = {{"occupancy", FieldName::kOccupancy},
                                                          {"distance", FieldName::kDistance},
                                                          {"visibility", FieldName::kVisibility}};
  return kNames;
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
