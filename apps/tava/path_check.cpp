#include "path_check.hpp"

namespace tava::cli {

void add_waypoint_path_options(CLI::App& command, WaypointPathOptions& options) {
  command.add_option("--scenario", options.scenario, "scenario file (YAML)")->required();
  command.add_option("--path", options.path, "waypoint file, one 'x y z' per line")->required();
  command.add_option("--out", options.out, "JSON result file (default: stdout)");
  command
      .add_option("--max-contacts", options.max_contacts,
                  "a path that needs more contacts at once is infeasible")
      ->check(CLI::NonNegativeNumber);
}

}  // namespace tava::cli
