// `tava assist --scenario S --task T [--task T2 ...] [--viewpoint [TASK=]x,y,z] [--seed K]
// --out F.json [--figure F.svg]`: the autonomous mission in the simulator. The mission executive
// takes off, plans to the best viewpoint of each task in turn (risk-aware, with tether contacts),
// flies there on tether-based localization alone, holds with the camera on the task, returns along
// the flown path and lands; faults (lost telemetry, collision risk, the tether's limit) make it
// hold, return and land. The report says what happened, against the simulator's ground truth:
// a mission in which the airframe touched an obstacle or the tether wrapped an object that
// forbids it is "unsafe" (exit 5), whatever the executive made of it.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "cli_common.hpp"
#include "flight_options.hpp"
#include "selection_options.hpp"
#include "tava/core/error.hpp"
#include "tava/scenario/command_script.hpp"
#include "tava/session/assist_mission.hpp"
#include "tava/session/task_views.hpp"

namespace tava::cli {
namespace {

struct AssistOptions {
  std::string scenario;
  std::vector<std::string> tasks;
  std::vector<std::string> viewpoints;  // "[TASK=]x,y,z"; a task without one: chosen by utility
  std::vector<std::string> faults;
  std::string out;
  std::string figure;
  std::uint64_t seed = 1;
  double view_hold = MissionConfig{}.view_hold_seconds;
  double speed = 0.0;         // 0: simulated time, as fast as it runs
  double duration = 0.0;      // 0: until the mission ends
  std::string commands;       // a command script; none when empty
  std::string record;         // MCAP recording of the live bus; none when empty
  std::string tuning;         // a tuning file; the library's defaults when empty
  SelectionConfig selection;  // --rule, --risk-budget, --pareto
  FlightSettings flight;      // localization, hover wander, tensions, plausibility margin
};

// "[TASK=]x,y,z": a manual viewpoint for TASK, or for the first task.
std::pair<std::string, Vec3> parse_viewpoint(const std::string& text, const std::string& first) {
  const std::size_t equals = text.find('=');
  const std::string task = equals == std::string::npos ? first : text.substr(0, equals);
  const std::string numbers = equals == std::string::npos ? text : text.substr(equals + 1);
  Vec3 point = Vec3::Zero();
  std::size_t begin = 0;
  int axis = 0;
  bool ok = true;
  for (; axis < 3 && ok; ++axis) {
    const std::size_t end = axis < 2 ? numbers.find(',', begin) : numbers.size();
    ok = end != std::string::npos &&
         CLI::detail::lexical_cast(numbers.substr(begin, end - begin), point[axis]) &&
         std::isfinite(point[axis]);
    begin = end + 1;
  }
  if (!ok || task.empty()) {
    throw UsageError("--viewpoint '" + text + "': expected [TASK=]x,y,z in metres");
  }
  return {task, point};
}

// "lost-telemetry@START:DURATION" (seconds of vehicle time).
TelemetryOutage parse_fault(const std::string& text) {
  const std::string prefix = "lost-telemetry@";
  const std::size_t colon = text.find(':');
  double start = 0.0;
  double duration = 0.0;
  if (text.rfind(prefix, 0) != 0 || colon == std::string::npos ||
      !CLI::detail::lexical_cast(text.substr(prefix.size(), colon - prefix.size()), start) ||
      !CLI::detail::lexical_cast(text.substr(colon + 1), duration) || !(start >= 0.0) ||
      !(duration >= 0.0) || !std::isfinite(start + duration)) {
    throw UsageError("--fault '" + text +
                     "': expected lost-telemetry@START:DURATION in seconds, e.g. "
                     "lost-telemetry@30:5");
  }
  return {start, duration};
}

int run_assist(const AssistOptions& options) {
  AssistSettings settings;
  // Checked before anything is computed: a bad script or tuning is bad input; nothing flies.
  if (!options.commands.empty()) settings.commands = load_command_script(options.commands);
  if (!options.tuning.empty()) settings.tuning = load_tuning(options.tuning);
  const LoadedMap loaded = load_map(options.scenario);
  settings.tasks = options.tasks;
  for (const std::string& fault : options.faults) settings.outages.push_back(parse_fault(fault));
  for (const std::string& text : options.viewpoints) {
    const auto [task, point] = parse_viewpoint(text, options.tasks.front());
    if (std::find(options.tasks.begin(), options.tasks.end(), task) == options.tasks.end()) {
      throw UsageError(fmt::format("--viewpoint '{}': '{}' is not one of the --task", text, task));
    }
    settings.viewpoints[task] = point;
  }
  settings.seed = options.seed;
  settings.view_hold = options.view_hold;
  settings.flight = options.flight;
  settings.figure = !options.figure.empty();
  settings.speed = options.speed;
  settings.max_duration = options.duration;
  settings.selection = options.selection;
  settings.record = options.record;
  for (const std::string& task : options.tasks) find_task_or_fail(loaded.scenario, task);
  const PlanningSetup setup(loaded);
  AssistResult result = fly_assist_mission(setup, settings);
  if (settings.figure) {
    write_text(result.figure, options.figure);
    result.report["figure"] = options.figure;
  }
  write_json(result.report, options.out);
  spdlog::info("{}", result.summary);
  if (!result.reason.empty()) spdlog::warn("{}", result.reason);
  return static_cast<int>(result.exit_code);
}

// `assist` and `run` take the same options; `run` is the live system without a network, on the
// wall clock by default and driven by a command script.
void add_mission_command(CLI::App& app, CommandList& commands, const char* name,
                         const char* description, double default_speed) {
  auto options = std::make_shared<AssistOptions>();
  options->speed = default_speed;
  CLI::App* command = app.add_subcommand(name, description);
  command->add_option("--scenario", options->scenario, "scenario file (YAML)")->required();
  command->add_option("--task", options->tasks, "task to serve (repeat for a sequence)")
      ->required();
  command->add_option("--viewpoint", options->viewpoints,
                      "fly to this viewpoint for TASK (default: the first task) instead of "
                      "choosing one: [TASK=]x,y,z in metres (repeatable)");
  command->add_option("--seed", options->seed, "simulator seed");
  command->add_option("--out", options->out, "report (JSON); stdout when omitted");
  command->add_option("--figure", options->figure, "mission figure (SVG)");
  command
      ->add_option("--hold", options->view_hold,
                   "seconds at each viewpoint with the camera on the task")
      ->check(CLI::Range(0.0, 3600.0));
  command
      ->add_option("--speed", options->speed,
                   "fly on the wall clock at this speed-up (1: real time), planning on its own "
                   "thread while the UAV holds; 0: simulated time, as fast as it runs")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  command
      ->add_option("--duration", options->duration,
                   "stop after this many seconds of the clock, the UAV holding (outcome "
                   "'stopped')")
      ->check(CLI::Range(0.0, 1e6));
  command->add_option("--commands", options->commands,
                      "command script (YAML): operator commands at times of the clock");
  command->add_option("--tuning", options->tuning,
                      "tuning file (YAML): loop, recorder, mission, executor, follower, simulator");
  command->add_option("--record", options->record,
                      "record the live bus to this MCAP file (Foxglove, Lichtblick open it)");
  command->add_option("--fault", options->faults,
                      "inject a fault: lost-telemetry@START:DURATION (seconds; repeatable)");
  add_flight_options(*command, options->flight);
  add_selection_options(*command, options->selection);
  commands.push_back({command, [options] { return run_assist(*options); }});
}

}  // namespace

void add_assist(CLI::App& app, CommandList& commands) {
  add_mission_command(app, commands, "assist",
                      "fly the autonomous visual-assistance mission for a sequence of tasks in "
                      "the simulator (simulated time by default)",
                      0.0);
  add_mission_command(app, commands, "run",
                      "the live system without a network: the mission on the wall clock (real "
                      "time by default), driven by a command script",
                      1.0);
}

}  // namespace tava::cli
