// The options of the commands that read a waypoint path against a scenario (`tava tether
// contacts`, `tava risk eval`); the checks are the session's (checked_path.hpp).
#pragma once

#include <string>
#include <vector>

#include "cli_common.hpp"
#include "tava/session/checked_path.hpp"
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

}  // namespace tava::cli
