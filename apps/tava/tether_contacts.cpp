// `tava tether contacts --scenario S --path P.txt [--out F.json]`: where the tether wraps the
// scenario's obstacles as the UAV flies a path from the reel, waypoint by waypoint
// ([Xiao2018plan: contact-point planning, Algorithm 4], Algorithm 4; docs/architecture.md "Where a
// contact lies").
#include <spdlog/spdlog.h>

#include <string>

#include "cli_common.hpp"
#include "path_check.hpp"
#include "tava/core/error.hpp"
#include "tava/session/path_reports.hpp"

namespace tava::cli {
namespace {

using TetherContactsOptions = WaypointPathOptions;

int run_tether_contacts(const TetherContactsOptions& options) {
  const LoadedMap loaded = load_map(options.scenario);
  const CheckedPath path = load_checked_path(loaded, options.path);
  const PathReport result = tether_contacts_of(loaded, path, options.max_contacts);
  write_json(result.report, options.out);
  for (const std::string& line : result.summary) spdlog::info("{}", line);
  // The report is written first, so that it shows how far the plan got.
  if (result.failure) throw InfeasibleError(*result.failure);
  return 0;
}

}  // namespace

void add_tether_contacts(CLI::App& tether_command, CommandList& commands) {
  auto options = std::make_shared<TetherContactsOptions>();
  CLI::App* command = tether_command.add_subcommand(
      "contacts", "plan where the tether wraps obstacles along a waypoint path");
  add_waypoint_path_options(*command, *options);
  commands.push_back({command, [options] { return run_tether_contacts(*options); }});
}

}  // namespace tava::cli
