#include "tava/session/assist_mission.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>

#include "tava/assist/flight_metrics.hpp"
#include "tava/core/stopwatch.hpp"
#include "tava/io/file_bytes.hpp"
#include "tava/render/mission_figure.hpp"
#include "tava/runtime/control_loop.hpp"
#include "tava/runtime/recorder.hpp"
#include "tava/session/map_scene.hpp"
#include "tava/session/plan_report.hpp"
#include "tava/session/scenario_planner.hpp"
#include "tava/session/task_views.hpp"
#include "tava/tether/contact_edge.hpp"

namespace tava {
namespace {

// Per leg, against ground truth.
struct LegRecord {
  ErrorSummary cross_track;
  ErrorSummary localization;
  std::vector<Vec3> trajectory;
  std::vector<Vec3> tether;  // at the leg's last tick
};

// The scenario file, carried in a recording (when the scenario came from a file).
std::vector<RecordedFile> recorded_files(const Scenario& scenario) {
  if (!std::filesystem::is_regular_file(scenario.source)) return {};
  constexpr std::size_t kMaxScenarioBytes = 16 << 20;
  return {{std::filesystem::path(scenario.source).filename().string(), "application/yaml",
           read_file_bytes(scenario.source, kMaxScenarioBytes)}};
}

nlohmann::json recording_json(const RecordingReport& recording) {
  return {{"path", recording.path},       {"messages", recording.messages},
          {"chunks", recording.chunks},   {"bytes", recording.bytes},
          {"dropped", recording.dropped}, {"error", recording.error}};
}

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

}  // namespace

MissionConfig mission_config_for(const PlanningSetup& setup, const FlightSettings& flight,
                                 double view_hold, const MissionConfig& base) {
  const LoadedMap& loaded = setup.loaded();
  const Scenario& scenario = loaded.scenario;
  MissionConfig config = base;
  config.hover_point = setup.default_start();
  config.max_tether_length = scenario.uav.max_tether_length;
  config.view_hold_seconds = view_hold;
  configure_executor(flight, loaded.map, config.executor);
  config.executor.follower.contact_feedback.edge = [&loaded](const ContactPoint& contact) {
    return contact_edge_in(loaded.map, contact);
  };
  // The operator's commands are checked against the scenario before the mission takes them.
  config.task_problem = [&scenario](const std::string& name) -> std::string {
    try {
      find_task_or_fail(scenario, name);
    } catch (const InputError& error) {
      return error.message();
    }
    return "";
  };
  config.viewpoint_problem = [&setup](const Vec3& viewpoint) {
    return setup.viewpoint_problem(viewpoint);
  };
  const ScalarField& distance = setup.distance();
  const double radius = scenario.uav.radius;
  config.clearance_at = [&distance, radius](const Vec3& point) {
    const std::optional<Index3> voxel = distance.geometry.voxel_containing(point);
    // Outside the map nothing is near; the executor's plausibility rule judges such estimates.
    if (!voxel) return std::numeric_limits<double>::infinity();
    return static_cast<double>(distance.at(*voxel)) - 0.5 * distance.geometry.resolution - radius;
  };
  return config;
}

AssistResult fly_assist_mission(const PlanningSetup& setup, const AssistSettings& settings) {
  const auto clock = std::chrono::steady_clock::now();
  const LoadedMap& loaded = setup.loaded();
  const Scenario& scenario = loaded.scenario;
  for (const std::string& task : settings.tasks) find_task_or_fail(scenario, task);
  ScenarioPlanner planner(setup, settings.viewpoints, settings.selection);

  const Vec3 reel = scenario.ugv.reel_position();
  TetheredUavSim sim(
      loaded.map, reel, scenario.uav.body_radius, scenario.uav.max_tether_length,
      scenario.uav.rate_limits(),
      sim_config_for(scenario, settings.seed, settings.flight, true, settings.tuning.sim));
  FaultInjectingVehicle vehicle(sim, settings.outages);
  MissionConfig config =
      mission_config_for(setup, settings.flight, settings.view_hold, settings.tuning.mission);
  // The deadline bounds the planner's work, which takes wall time: on a clock `speed` times
  // faster it is that many clock seconds.
  if (settings.speed > 0.0) config.plan_deadline *= settings.speed;
  config.runners_up = settings.selection.alternatives;
  const double radius = scenario.uav.radius;

  // The recording opens before anything flies, so an unwritable path stops the run first.
  std::unique_ptr<LiveBus> bus;
  std::unique_ptr<Recorder> recorder;
  if (!settings.record.empty()) {
    bus = std::make_unique<LiveBus>();
    recorder = std::make_unique<Recorder>(
        settings.record, *bus, recorded_files(scenario),
        std::vector<ChannelMessage>{{LiveChannel::kMapScene, map_scene(scenario.map, loaded.map)}},
        settings.tuning.recorder);
  }
  std::vector<LegRecord> records;
  MissionExecutive mission(vehicle.limits(), vehicle.telemetry_period(), config, settings.tasks);
  ClearanceRecord clearance(scenario.uav);
  FlightTrace trace(settings.flight.trace);
  const auto fly_clock = std::chrono::steady_clock::now();
  const auto observe = [&](std::size_t leg, const Telemetry& telemetry,
                           const FollowerStatus& status) {
    trace.add(telemetry, status, sim);
    if (bus)
      bus->truth.publish(
          {sim.time(), sim.true_position(), telemetry.attitude, sim.tether_polyline()});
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
  };
  // The live loop: plans on their own thread; in simulated time the clock waits for them.
  std::unique_ptr<Clock> loop_clock;
  if (settings.speed > 0.0) {
    loop_clock = std::make_unique<WallClock>(settings.speed);
  } else {
    loop_clock = std::make_unique<SimulatedClock>();
  }
  ControlLoopConfig loop_config = settings.tuning.loop;
  loop_config.period = vehicle.telemetry_period();
  loop_config.max_duration = settings.max_duration;
  loop_config.commands = settings.commands;
  LoopReport timing;
  {
    PlanningWorker worker(planner);
    ControlLoop loop(*loop_clock, vehicle, worker, loop_config, bus.get());
    timing = loop.run(
        mission,
        [&vehicle] {
          vehicle.advance();
          return vehicle.time();
        },
        observe);
  }  // the worker has stopped: the planner's plans may be read
  const std::optional<RecordingReport> recording =
      recorder ? std::optional<RecordingReport>(recorder->finish()) : std::nullopt;
  const MissionReport& report = mission.report();
  const double fly_ms = milliseconds_since(fly_clock);
  const auto wall_ms = [&settings](double clock_seconds) {
    return settings.speed > 0.0 ? 1e3 * clock_seconds / settings.speed : 0.0;
  };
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
  nlohmann::json commands = nlohmann::json::array();
  for (const AnsweredCommand& given : timing.commands) {
    commands.push_back({{"time_s", given.time},
                        {"command", to_string(given.command.kind)},
                        {"accepted", given.answer.accepted},
                        {"reason", given.answer.reason}});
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
  // A run its duration ended is neither completed nor failed: the vehicle holds where it is.
  const char* outcome = timing.stopped_at_duration && !safety.unsafe()
                            ? "stopped"
                            : reported_outcome(report.outcome, safety);
  std::string reason = safety.reason();
  if (timing.stopped_at_duration) {
    reason += fmt::format("{}the run ended at its duration ({:.1f} s), the vehicle holding",
                          reason.empty() ? "" : "; ", settings.max_duration);
  }
  if (!report.reason.empty()) reason += (reason.empty() ? "" : "; ") + report.reason;
  nlohmann::json result = {
      {"scenario", scenario.name},
      {"tasks", settings.tasks},
      {"seed", settings.seed},
      {"primitive",
       settings.flight.primitive == PrimitiveKind::kPosition ? "position" : "velocity"},
      {"localization", localization_name(settings.flight.localization)},
      {"wander_radius_m", settings.flight.wander_radius},
      {"outcome", outcome},
      {"mission_outcome", mission.finished() ? to_string(report.outcome) : "under_way"},
      {"reason", reason},
      {"landed", report.landed},
      {"tasks_served", report.tasks_served},
      {"legs", legs},
      {"log", log},
      {"commands", commands},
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
      {"loop",
       {{"clock", settings.speed > 0.0 ? "wall" : "simulated"},
        {"speed", settings.speed},
        {"realtime", timing.realtime},
        {"ticks", timing.ticks},
        {"plans", timing.plans},
        {"plans_cancelled", timing.plans_cancelled},
        // Wall milliseconds (the clock's seconds are `speed` times longer).
        {"lateness_ms",
         {{"p50", wall_ms(timing.lateness_p50)},
          {"p99", wall_ms(timing.lateness_p99)},
          {"max", wall_ms(timing.lateness_max)}}}}},
      {"timings_ms",
       {{"load", loaded.load_ms},
        {"build", loaded.build_ms},
        {"fields", setup.fields_ms()},
        {"mission", fly_ms},
        {"total", loaded.load_ms + loaded.build_ms + milliseconds_since(clock)}}},
  };
  if (recording) result["recording"] = recording_json(*recording);
  AssistResult out;
  if (settings.figure) {
    out.figure =
        render_mission_figure(figure_of(loaded, setup.inflated(), report, outcome, records));
  }
  out.summary = fmt::format(
      "mission {}{}: {} of {} tasks served, {} legs, {} collisions, {} forbidden contacts, "
      "{:.1f} s inside the {:.2f} m flight tolerance, landed: {}; {:.0f} s flown in {:.0f} ms",
      outcome, safety.unsafe() ? fmt::format(" (executive: {})", to_string(report.outcome)) : "",
      report.tasks_served.size(), settings.tasks.size(), report.legs.size(),
      safety.collisions.size(), safety.forbidden_contacts.size(), clearance.below_tolerance_s(),
      radius, report.landed ? "yes" : "no", sim.time(), milliseconds_since(clock));
  out.reason = reason;
  out.report = std::move(result);
  // Unsafe is the worst: the flight touched what it must not. A task without a safe plan is
  // "no feasible answer"; a fault the mission handled is neither.
  if (safety.unsafe()) {
    out.exit_code = ExitCode::kUnsafe;
  } else if (mission.finished() && report.outcome == MissionOutcome::kPartial) {
    out.exit_code = ExitCode::kInfeasible;
  }
  return out;
}

}  // namespace tava
