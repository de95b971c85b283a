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
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "cli_common.hpp"
#include "flight_setup.hpp"
#include "plan_pipeline.hpp"
#include "task_views.hpp"
#include "tava/assist/flight_metrics.hpp"
#include "tava/assist/mission.hpp"
#include "tava/assist/stepped_flight.hpp"
#include "tava/core/error.hpp"
#include "tava/render/mission_figure.hpp"
#include "tava/sim/fault_injection.hpp"
#include "tava/tether/contact_edge.hpp"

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
  FlightOptions flight;  // localization, hover wander, tensions, plausibility margin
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

// The risk-aware planner behind the mission: the scenario's fields, computed once, and each
// task's quality map, computed on first use. It keeps each plan's JSON for the report.
class ScenarioPlanner final : public MissionPlanner {
 public:
  ScenarioPlanner(const LoadedMap& loaded, const PlanningSetup& setup,
                  std::map<std::string, Vec3> manual)
      : loaded_(loaded), setup_(setup), manual_(std::move(manual)) {}

  MissionRoute plan_to(const std::string& task_name, const Vec3& from) override {
    const TaskSpec& task = find_task_or_fail(loaded_.scenario, task_name);
    const TaskViews& views = views_of(task);
    const TaskPlan plan = setup_.plan(from, views, TaskPlannerConfig{});
    plans_.push_back(plan_json(loaded_, setup_, task, from, views, plan));
    MissionRoute route;
    route.waypoints = plan.contacts.waypoints;
    route.viewpoint = plan.best.candidate.position;
    route.task_point = task.point;
    route.risk = plan.breakdown.risk;
    route.reward = plan.best.reward;
    route.utility = plan.best.utility;
    return route;
  }

  const nlohmann::json& plans() const { return plans_; }

 private:
  const TaskViews& views_of(const TaskSpec& task) {
    auto found = views_.find(task.name);
    if (found == views_.end()) {
      const auto manual = manual_.find(task.name);
      found = views_
                  .emplace(task.name, manual != manual_.end()
                                          ? setup_.manual_view(task, manual->second, "--viewpoint")
                                          : setup_.views_of(task))
                  .first;
    }
    return found->second;
  }

  const LoadedMap& loaded_;
  const PlanningSetup& setup_;
  std::map<std::string, Vec3> manual_;
  std::map<std::string, TaskViews> views_;
  nlohmann::json plans_ = nlohmann::json::array();
};

// Per leg, against ground truth.
struct LegRecord {
  ErrorSummary cross_track;
  ErrorSummary localization;
  std::vector<Vec3> trajectory;
  std::vector<Vec3> tether;  // at the leg's last tick
};

std::vector<Vec3> positions_of(const std::vector<PlannedWaypoint>& waypoints) {
  std::vector<Vec3> positions;
  positions.reserve(waypoints.size());
  for (const PlannedWaypoint& waypoint : waypoints) positions.push_back(waypoint.position);
  return positions;
}

std::vector<Vec3> contacts_of(const std::vector<PlannedWaypoint>& waypoints) {
  std::vector<Vec3> contacts;
  for (const PlannedWaypoint& waypoint : waypoints) {
    for (std::size_t c = 1; c < waypoint.stack.size(); ++c) {
      const Vec3& point = waypoint.stack[c].point;
      const bool known = std::any_of(contacts.begin(), contacts.end(),
                                     [&](const Vec3& other) { return other.isApprox(point); });
      if (!known) contacts.push_back(point);
    }
  }
  return contacts;
}

nlohmann::json leg_json(const MissionLegReport& leg, const LegRecord& record) {
  return {{"kind", leg.kind},
          {"task", leg.task},
          {"planned", leg.planned},
          {"reason", leg.reason},
          {"outcome", leg.planned ? to_string(leg.execution.outcome) : "not_planned"},
          {"waypoints", leg.route.waypoints.size()},
          {"waypoints_reached", leg.execution.waypoints_reached},
          {"max_contacts",
           leg.route.waypoints.empty()
               ? 0U
               : std::max_element(leg.route.waypoints.begin(), leg.route.waypoints.end(),
                                  [](const auto& a, const auto& b) {
                                    return a.contact_count() < b.contact_count();
                                  })
                     ->contact_count()},
          {"viewpoint", json_of(leg.route.viewpoint)},
          {"risk", leg.route.risk},
          {"reward", leg.route.reward},
          {"utility", leg.route.utility},
          {"start_time_s", leg.execution.start_time},
          {"end_time_s", leg.execution.end_time},
          {"holding_s", leg.execution.holding_time},
          {"cross_track_error_m",
           {{"mean", record.cross_track.mean()}, {"max", record.cross_track.max}}},
          {"localization_error_m",
           {{"mean", record.localization.mean()}, {"max", record.localization.max}}}};
}

MissionFigureInput figure_of(const LoadedMap& loaded, const InflatedMask& inflated,
                             const MissionReport& report, const char* outcome,
                             const std::vector<LegRecord>& records) {
  MissionFigureInput figure;
  figure.map = &loaded.map;
  figure.inflated = &inflated;
  figure.reel = loaded.scenario.ugv.reel_position();
  figure.title = fmt::format("{}: mission {}", loaded.scenario.name, outcome);
  for (std::size_t n = 0; n < report.legs.size(); ++n) {
    const MissionLegReport& leg = report.legs[n];
    if (!leg.planned) continue;
    MissionLeg drawn;
    drawn.label = leg.kind == "transit" ? leg.task : leg.kind;
    drawn.waypoints = positions_of(leg.route.waypoints);
    drawn.contacts = contacts_of(leg.route.waypoints);
    if (n < records.size()) {
      drawn.trajectory = records[n].trajectory;
      drawn.tether = records[n].tether;
    }
    drawn.has_viewpoint = leg.kind == "transit";
    drawn.viewpoint = leg.route.viewpoint;
    drawn.task_point = leg.route.task_point;
    drawn.task_name = leg.task;
    figure.legs.push_back(std::move(drawn));
  }
  return figure;
}

int run_assist(const AssistOptions& options) {
  const auto clock = std::chrono::steady_clock::now();
  const LoadedMap loaded = load_map(options.scenario);
  const Scenario& scenario = loaded.scenario;
  for (const std::string& task : options.tasks) find_task_or_fail(scenario, task);
  std::vector<TelemetryOutage> outages;
  for (const std::string& fault : options.faults) outages.push_back(parse_fault(fault));
  const PlanningSetup setup(loaded);
  std::map<std::string, Vec3> manual;
  for (const std::string& text : options.viewpoints) {
    const auto [task, point] = parse_viewpoint(text, options.tasks.front());
    if (std::find(options.tasks.begin(), options.tasks.end(), task) == options.tasks.end()) {
      throw UsageError(fmt::format("--viewpoint '{}': '{}' is not one of the --task", text, task));
    }
    // Checked before anything flies: a bad viewpoint is bad input, not a mission fault.
    setup.manual_view(find_task_or_fail(scenario, task), point, "--viewpoint");
    manual[task] = point;
  }
  ScenarioPlanner planner(loaded, setup, manual);

  const Vec3 reel = scenario.ugv.reel_position();
  TetheredUavSim sim(loaded.map, reel, scenario.uav.body_radius, scenario.uav.max_tether_length,
                     scenario.uav.rate_limits(),
                     sim_config_for(scenario, options.seed, options.flight, true));
  FaultInjectingVehicle vehicle(sim, outages);
  MissionConfig config;
  config.hover_point = setup.default_start();
  config.max_tether_length = scenario.uav.max_tether_length;
  config.view_hold_seconds = options.view_hold;
  configure_executor(options.flight, loaded.map, config.executor);
  config.executor.follower.contact_feedback.edge = [&loaded](const ContactPoint& contact) {
    return contact_edge_in(loaded.map, contact);
  };
  const ScalarField& distance = setup.distance();
  const double radius = scenario.uav.radius;
  config.clearance_at = [&distance, radius](const Vec3& point) {
    const std::optional<Index3> voxel = distance.geometry.voxel_containing(point);
    if (!voxel) return std::numeric_limits<double>::infinity();  // outside: the rule above
    return static_cast<double>(distance.at(*voxel)) - 0.5 * distance.geometry.resolution - radius;
  };

  std::vector<LegRecord> records;
  std::vector<std::vector<Vec3>> leg_paths;  // the polyline each leg's cross-track is against
  MissionExecutive mission(vehicle.limits(), vehicle.telemetry_period(), config, options.tasks);
  ClearanceRecord clearance(scenario.uav);
  FlightTrace trace(options.flight.trace);
  const auto fly_clock = std::chrono::steady_clock::now();
  const MissionReport report =
      fly_mission(vehicle, planner, mission,
                  [&](std::size_t leg, const Telemetry& telemetry, const FollowerStatus& status) {
                    trace.add(telemetry, status, sim);
                    // Holds after a fault count; take-off and landing pass the platform by
                    // design (the simulator does not count their touches either).
                    if (sim.state() == FlightState::kFlying) {
                      clearance.add(sim, sim.telemetry_period());
                    }
                    if (leg == kNoLeg) return;
                    if (records.size() <= leg) records.resize(leg + 1);
                    LegRecord& record = records[leg];
                    const Vec3& truth = sim.true_position();
                    record.trajectory.push_back(truth);
                    record.tether = sim.tether_polyline();
                    if (status.waypoint >= 1 && !status.finished) {
                      record.localization.add((status.estimate - truth).norm());
                    }
                  });
  const double fly_ms = milliseconds_since(fly_clock);
  records.resize(report.legs.size());
  // Cross-track error of each leg's true trajectory against its planned polyline.
  for (std::size_t n = 0; n < report.legs.size(); ++n) {
    const std::vector<Vec3> polyline = positions_of(report.legs[n].route.waypoints);
    if (polyline.empty()) continue;
    for (const Vec3& truth : records[n].trajectory) {
      records[n].cross_track.add(cross_track_error(truth, polyline));
    }
  }

  nlohmann::json legs = nlohmann::json::array();
  for (std::size_t n = 0; n < report.legs.size(); ++n) {
    legs.push_back(leg_json(report.legs[n], records[n]));
  }
  nlohmann::json log = nlohmann::json::array();
  for (const MissionLogEntry& entry : report.log) {
    log.push_back({{"time_s", entry.time}, {"what", entry.what}});
  }
  MissionSafety safety;
  for (const SimEvent& event : sim.events()) {
    if (event.kind == SimEvent::Kind::kCollision) safety.collisions.push_back(event.object);
    if (event.kind == SimEvent::Kind::kForbiddenContact) {
      safety.forbidden_contacts.push_back(event.object);
    }
  }
  const char* outcome = reported_outcome(report.outcome, safety);
  std::string reason = safety.reason();
  if (!report.reason.empty()) reason += (reason.empty() ? "" : "; ") + report.reason;
  nlohmann::json result = {
      {"scenario", scenario.name},
      {"tasks", options.tasks},
      {"seed", options.seed},
      {"primitive", options.flight.primitive == PrimitiveKind::kPosition ? "position" : "velocity"},
      {"localization", localization_name(options.flight.localization)},
      {"wander_radius_m", options.flight.wander_radius},
      {"outcome", outcome},
      {"mission_outcome", to_string(report.outcome)},
      {"reason", reason},
      {"landed", report.landed},
      {"tasks_served", report.tasks_served},
      {"legs", legs},
      {"log", log},
      {"collisions", safety.collisions.size()},
      {"clearance", clearance.json()},
      {"contacts",
       {{"formed", count_events(sim, SimEvent::Kind::kContactFormed)},
        {"released", count_events(sim, SimEvent::Kind::kContactReleased)},
        {"forbidden", safety.forbidden_contacts.size()}}},
      {"telemetry_samples_lost", vehicle.samples_lost()},
      {"events", events_json(sim)},
      {"plans", planner.plans()},
      {"simulated_s", sim.time()},
      {"timings_ms",
       {{"load", loaded.load_ms},
        {"build", loaded.build_ms},
        {"fields", setup.fields_ms()},
        {"mission", fly_ms},
        {"total", milliseconds_since(clock)}}},
  };
  if (!options.figure.empty()) {
    write_text(render_mission_figure(figure_of(loaded, setup.inflated(), report, outcome, records)),
               options.figure);
    result["figure"] = options.figure;
  }
  write_json(result, options.out);
  spdlog::info(
      "mission {}{}: {} of {} tasks served, {} legs, {} collisions, {} forbidden contacts, "
      "{:.1f} s inside the {:.2f} m flight tolerance, landed: {}; {:.0f} s flown in {:.0f} ms",
      outcome, safety.unsafe() ? fmt::format(" (executive: {})", to_string(report.outcome)) : "",
      report.tasks_served.size(), options.tasks.size(), report.legs.size(),
      safety.collisions.size(), safety.forbidden_contacts.size(), clearance.below_tolerance_s(),
      radius, report.landed ? "yes" : "no", sim.time(), milliseconds_since(clock));
  if (!reason.empty()) spdlog::warn("{}", reason);
  // Unsafe is the worst: the flight touched what it must not. A task without a safe plan is
  // "no feasible answer"; a fault the mission handled is neither.
  if (safety.unsafe()) return static_cast<int>(ExitCode::kUnsafe);
  return report.outcome == MissionOutcome::kPartial ? static_cast<int>(ExitCode::kInfeasible) : 0;
}

}  // namespace

void add_assist(CLI::App& app, CommandList& commands) {
  auto options = std::make_shared<AssistOptions>();
  CLI::App* command = app.add_subcommand(
      "assist",
      "fly the autonomous visual-assistance mission for a sequence of tasks in the "
      "simulator");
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
  command->add_option("--fault", options->faults,
                      "inject a fault: lost-telemetry@START:DURATION (seconds; repeatable)");
  add_flight_options(*command, options->flight);
  commands.push_back({command, [options] { return run_assist(*options); }});
}

}  // namespace tava::cli
