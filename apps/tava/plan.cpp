// `tava plan --scenario S --task T [--start x,y,z] --out plan.json [--path-out P.txt]`: the
// viewpoint of best utility (reward / risk) for a task, the minimum-risk path there with its
// tether contacts, the risk breakdown, the alternatives considered, and timings; the path also
// as a path file, for `tava fly`, `tava tether contacts` and `tava risk eval`.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>

#include "cli_common.hpp"
#include "selection_options.hpp"
#include "tava/core/angles.hpp"
#include "tava/io/path_file.hpp"
#include "tava/session/plan_baselines.hpp"
#include "tava/session/plan_report.hpp"
#include "tava/session/planning_setup.hpp"
#include "tava/session/task_views.hpp"

namespace tava::cli {
namespace {

struct PlanOptions {
  std::string scenario;
  std::string task;
  std::string out;
  std::string path_out;  // empty: no path file
  std::vector<double> start;
  std::vector<double> viewpoint;  // empty: choose among the quality map's candidates
  std::size_t alternatives = 4;
  double discount = -1.0;
  bool baselines = false;
  SelectionConfig selection;  // --rule, --risk-budget, --pareto
};

// The plan's waypoints (the JSON's "path" positions) as a path file, with a header saying
// what they are.
std::string path_file_text(const LoadedMap& loaded, const TaskSpec& task, const TaskPlan& plan) {
  std::vector<Vec3> waypoints;
  waypoints.reserve(plan.contacts.waypoints.size());
  for (const PlannedWaypoint& waypoint : plan.contacts.waypoints) {
    waypoints.push_back(waypoint.position);
  }
  const Vec3& view = plan.best.candidate.position;
  return format_path(
      waypoints,
      {fmt::format("tava plan: scenario '{}', task '{}'", loaded.scenario.name, task.name),
       fmt::format("viewpoint ({:.3f}, {:.3f}, {:.3f}) ({}), reward {}, risk {}, {} waypoint{}",
                   view.x(), view.y(), view.z(), plan.best.candidate.viewpoint_id, plan.best.reward,
                   plan.breakdown.risk, waypoints.size(), waypoints.size() == 1 ? "" : "s")});
}

int run_plan(const PlanOptions& options) {
  const auto clock = std::chrono::steady_clock::now();
  const LoadedMap loaded = load_map(options.scenario);
  const TaskSpec& task = find_task_or_fail(loaded.scenario, options.task);
  const PlanningSetup setup(loaded);
  const Vec3 start = options.start.empty()
                         ? setup.default_start()
                         : Vec3(options.start[0], options.start[1], options.start[2]);
  TaskPlannerConfig config;
  config.selection = options.selection;
  config.selection.alternatives = options.alternatives;
  config.selection.discount = options.discount;
  const TaskViews views =
      options.viewpoint.empty()
          ? setup.views_of(task)
          : setup.manual_view(
                task, Vec3(options.viewpoint[0], options.viewpoint[1], options.viewpoint[2]),
                "--viewpoint");
  const TaskPlan plan = setup.plan(start, views, config);
  nlohmann::json result = plan_json(loaded, setup, task, start, views, plan, config.selection);
  if (options.baselines) {
    result["baselines"] = baselines_json(plan, plan_baselines(setup, plan, config.search));
  }
  result["timings_ms"]["total"] = milliseconds_since(clock);
  // The path file first: when it cannot be written, nothing else is.
  if (!options.path_out.empty()) {
    write_text(path_file_text(loaded, task, plan), options.path_out);
  }
  write_json(result, options.out);
  spdlog::info(
      "{}: viewpoint ({:.2f}, {:.2f}, {:.2f}) reward {:.3f}, risk {:.3f}, utility "
      "{:.3f}; {} waypoints, {} contacts at most; {} alternatives; {:.0f} ms",
      task.name, plan.best.candidate.position.x(), plan.best.candidate.position.y(),
      plan.best.candidate.position.z(), plan.best.reward, plan.best.risk, plan.best.utility,
      plan.contacts.waypoints.size(), plan.contacts.max_contact_count, plan.alternatives.size(),
      milliseconds_since(clock));
  return 0;
}

}  // namespace

void add_plan(CLI::App& app, CommandList& commands) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* command = app.add_subcommand(
      "plan", "choose the viewpoint of best reward/risk for a task and plan the path there");
  command->add_option("--scenario", options->scenario, "scenario file (YAML)")->required();
  command->add_option("--task", options->task, "task name (the scenario's tasks)")->required();
  command->add_option("--out", options->out, "plan (JSON); stdout when omitted");
  command->add_option("--path-out", options->path_out,
                      "also write the path's waypoints as a path file (one 'x y z' per line)");
  command
      ->add_option("--start", options->start,
                   "where the UAV is, x,y,z in metres (default: the hover point above the "
                   "reel)")
      ->delimiter(',')
      ->expected(3);
  command
      ->add_option("--viewpoint", options->viewpoint,
                   "fly to this viewpoint, x,y,z in metres, instead of choosing one")
      ->delimiter(',')
      ->expected(3);
  command->add_option("--alternatives", options->alternatives, "runners-up to report")
      ->check(CLI::Range(0, 100));
  command
      ->add_option("--discount", options->discount,
                   "collect reward along the path with this discount in [0, 1] (default: "
                   "reward at the destination only)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_flag("--baselines", options->baselines,
                    "also plan the shortest and the additive state-risk paths to the chosen "
                    "viewpoint and value them by the same risk");
  add_selection_options(*command, options->selection);
  commands.push_back({command, [options] { return run_plan(*options); }});
}

}  // namespace tava::cli
