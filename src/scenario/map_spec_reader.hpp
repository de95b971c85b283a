// Reading the `map:` section of a scenario: bounds, resolution, visibility and objects.
#pragma once

#include <string>

#include "scenario/yaml_reader.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava {

// The most objects one map may name: object ids are 16-bit and 0 means free space.
inline constexpr std::size_t kMaxMapObjects = 65535;

// Reads and validates the map section. Relative file paths are resolved against
// `scenario_folder`; the files themselves are read later, by build_map.
MapSpec read_map_spec(const YamlReader& map, const std::string& scenario_folder);

// A path as written in a scenario, made usable: relative paths are relative to its folder.
std::string resolve_scenario_path(const std::string& scenario_folder, const std::string& written);

}  // namespace tava
