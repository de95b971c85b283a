// Reading a waypoint path and checking it against a scenario before anything flies it: what
// `tava tether contacts`, `tava fly` and `tava risk eval` share (docs/formats.md, "Path files").
#pragma once

#include <string>
#include <vector>

#include "tava/io/path_file.hpp"
#include "tava/map/inflation.hpp"
#include "tava/session/loaded_map.hpp"

namespace tava {

// A path that lies inside the map and keeps the UAV clear of every obstacle.
struct CheckedPath {
  std::string source;  // the path file
  std::vector<Vec3> waypoints;
  std::vector<int> lines;  // the file line of each waypoint
  double read_ms = 0.0;    // reading and parsing the file
  double check_ms = 0.0;   // the checks, inflation included
};

// Reads `path_file` and checks it against the scenario's map; InputError at the line of the
// first waypoint that breaks a rule (exit code 3):
// - every waypoint lies inside the map's bounds;
// - the reel sees waypoint 0 (the UAV takes off from the reel straight to it);
// - no waypoint's voxel is blocked in the map inflated by the UAV's radius (the voxels where
//   the UAV's centre may not be), and no straight flight between consecutive waypoints
//   crosses such a voxel; the message names the obstacle that is too close.
CheckedPath load_checked_path(const LoadedMap& loaded, const std::string& path_file);

// The same checks on a path already read, with the inflated map already computed.
void check_path(const LoadedMap& loaded, const InflatedMask& inflated, const PathFile& path,
                const std::string& source);

}  // namespace tava
