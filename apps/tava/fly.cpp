// `tava fly --scenario S --path P.txt [--primitive position|velocity] [--seed K] --out F.json`:
// plans the tether contacts of a path, flies it in the simulator on tether-based localization
// alone, and reports the flight against ground truth (the session's fly_path).
#include <spdlog/spdlog.h>

#include "cli_common.hpp"
#include "flight_options.hpp"
#include "tava/session/checked_path.hpp"
#include "tava/session/path_flight.hpp"

namespace tava::cli {
namespace {

struct FlyOptions {
  std::string scenario;
  std::string path;
  std::string out;
  std::string tuning;  // a tuning file; the library's defaults when empty
  PathFlightSettings settings;
};

int run_fly(const FlyOptions& options) {
  PathFlightSettings settings = options.settings;
  if (!options.tuning.empty()) settings.tuning = load_tuning(options.tuning);
  const LoadedMap loaded = load_map(options.scenario);
  const CheckedPath path = load_checked_path(loaded, options.path);
  const PathFlightResult result = fly_path(loaded, path, settings);
  write_json(result.report, options.out);
  spdlog::info("{}", result.summary);
  if (!result.reason.empty()) spdlog::warn("{}", result.reason);
  return 0;
}

}  // namespace

void add_fly(CLI::App& app, CommandList& commands) {
  auto options = std::make_shared<FlyOptions>();
  CLI::App* command =
      app.add_subcommand("fly", "plan a path's tether contacts and fly it in the simulator");
  command->add_option("--scenario", options->scenario, "scenario file (YAML)")->required();
  command->add_option("--path", options->path, "path file: one waypoint 'x y z' per line")
      ->required();
  command->add_option("--out", options->out, "report (JSON); stdout when omitted");
  command->add_option("--task", options->settings.task,
                      "task the camera looks at (default: the first)");
  command->add_option("--seed", options->settings.seed, "simulator seed");
  command->add_option("--tuning", options->tuning,
                      "tuning file (YAML): executor, follower, simulator (its other sections too)");
  command->add_option("--hold", options->settings.hold, "seconds to hold at the last waypoint")
      ->check(CLI::Range(0.0, 3600.0));
  command
      ->add_option("--settle", options->settings.settle,
                   "seconds at the start of the hold its statistics leave out (the UAV settling)")
      ->check(CLI::Range(0.0, 3600.0));
  command->add_flag("!--no-slip", options->settings.contact_slip,
                    "contacts do not slip along edges");
  command->add_flag("!--no-contact-feedback", options->settings.contact_feedback,
                    "localize from the planned contacts, not moved along their edges");
  command
      ->add_option("--smoothness-step", options->settings.smoothness_step,
                   "resample the trajectory every this many metres for smoothness")
      ->check(CLI::Range(0.01, 10.0));
  add_flight_options(*command, options->settings.flight);
  commands.push_back({command, [options] { return run_fly(*options); }});
}

}  // namespace tava::cli
