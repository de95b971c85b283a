// `tava risk eval --scenario S --path P.txt [--out F.json]`: the formal risk of a given path
// ([Xiao2019phd: Eq 3.7]), state by state and element by element, as the planner values its own
// paths: the path checked as `tava fly` checks it, its tether contacts planned as `tava tether
// contacts` plans them, each waypoint's quantities from the scenario's fields.
#include <spdlog/spdlog.h>

#include <string>

#include "cli_common.hpp"
#include "path_check.hpp"
#include "tava/core/error.hpp"
#include "tava/session/path_reports.hpp"

namespace tava::cli {
namespace {

using RiskEvalOptions = WaypointPathOptions;

int run_risk_eval(const RiskEvalOptions& options) {
  const LoadedMap loaded = load_map(options.scenario);
  const PathReport result = risk_of_path(loaded, options.path, options.max_contacts);
  write_json(result.report, options.out);
  for (const std::string& line : result.summary) spdlog::info("{}", line);
  // The report is written first, so that it shows how far the plan got.
  if (result.failure) throw InfeasibleError(*result.failure);
  return 0;
}

}  // namespace

void add_risk_eval(CLI::App& risk_command, CommandList& commands) {
  auto options = std::make_shared<RiskEvalOptions>();
  CLI::App* command = risk_command.add_subcommand(
      "eval", "the formal risk of a waypoint path, per state and per element");
  add_waypoint_path_options(*command, *options);
  commands.push_back({command, [options] { return run_risk_eval(*options); }});
}

}  // namespace tava::cli
