// A scenario loaded and its map built, the start of every front end's work, and the fields the
// planner and the map commands compute from it.
#pragma once

#include <string>

#include "tava/map/scalar_field.hpp"
#include "tava/map/voxel_map.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava {

// A scenario with its map built, and how long each step took.
struct LoadedMap {
  Scenario scenario;
  VoxelMap map;
  double load_ms = 0.0;
  double build_ms = 0.0;
};
// Loads the scenario file and builds its map (logged). InputError on a bad file.
LoadedMap load_map(const std::string& scenario_path);
// Builds the map of a scenario already loaded (e.g. from text in memory).
LoadedMap load_map(Scenario scenario);

enum class FieldName { kOccupancy, kDistance, kVisibility };

// Computes a distance or visibility field (or the occupancy as one) with the scenario's
// settings, logging progress; `elapsed_ms` receives the time it took.
ScalarField compute_field(FieldName field, const LoadedMap& loaded, double& elapsed_ms);

}  // namespace tava
