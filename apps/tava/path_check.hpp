// Reading a waypoint path and checking it against a scenario before anything flies it: what
// `tava tether contacts` and `tava fly` share (docs/formats.md, "Path files").
#pragma once

#include <string>
#include <vector>

#include "cli_common.hpp"
#include "tava/io/path_file.hpp"
#include "tava/map/inflation.hpp"
#include "tava/tether/contact_planner.hpp"

namespace tava::cli {

// The options of a command that reads a waypoint path against a scenario.
struct WaypointPathOptions {
  std::string scenario;
  std::string path;
  std::string out;
  int max_contacts = ContactPlannerConfig{}.max_contacts;  // at once, or infeasible
};
// --scenario, --path (both required), --out, --max-contacts.
void add_waypoint_path_options(CLI::App& command, WaypointPathOptions& options);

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

}  // namespace tava::cli
