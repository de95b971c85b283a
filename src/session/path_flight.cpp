#include "tava/session/path_flight.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "tava/assist/executor.hpp"
#include "tava/assist/flight_metrics.hpp"
#include "tava/assist/stepped_flight.hpp"
#include "tava/core/angles.hpp"
#include "tava/core/error.hpp"
#include "tava/core/stopwatch.hpp"
#include "tava/session/json_of.hpp"
#include "tava/sim/tethered_uav_sim.hpp"
#include "tava/tether/contact_edge.hpp"
#include "tava/tether/contact_planner.hpp"

namespace tava {
namespace {

// What the observer gathers from every control tick, against the simulator's ground truth.
struct FlightRecord {
  ErrorSummary cross_track;
  ErrorSummary localization;
  std::vector<Vec3> trajectory;  // true positions while on the path
  Vec3 hold_truth_sum = Vec3::Zero();
  Vec3 hold_estimate_sum = Vec3::Zero();
  std::size_t hold_samples = 0;
  double path_start_time = -1.0;
  double path_end_time = -1.0;
  std::size_t max_follower_contacts = 0;
  std::size_t cone_ticks = 0;  // ticks the composite primitive flew by position control
};

const TaskSpec* view_task(const Scenario& scenario, const std::string& name) {
  if (name.empty()) return scenario.tasks.empty() ? nullptr : &scenario.tasks.front();
  if (const TaskSpec* task = scenario.find_task(name)) return task;
  throw InputError(scenario.source, "no task '" + name + "' to look at");
}

}  // namespace

PathFlightResult fly_path(const LoadedMap& loaded, const CheckedPath& path,
                          const PathFlightSettings& settings) {
  const Scenario& scenario = loaded.scenario;
  const TaskSpec* task = view_task(scenario, settings.task);
  const Vec3 view_target = task != nullptr ? task->point : path.waypoints.back();
  const Vec3 reel = scenario.ugv.reel_position();

  auto start = std::chrono::steady_clock::now();
  ContactPlannerConfig planner_config;
  planner_config.max_tether_length = scenario.uav.max_tether_length;
  const ContactPlan plan = plan_contacts(loaded.map, reel, path.waypoints, planner_config);
  const double plan_ms = milliseconds_since(start);
  spdlog::info("planned {} waypoints: {} contact events, at most {} contacts at once",
               plan.waypoints.size(), plan.events.size(), plan.max_contact_count);

  TetheredUavSim sim(loaded.map, reel, scenario.uav.body_radius, scenario.uav.max_tether_length,
                     scenario.uav.rate_limits(),
                     sim_config_for(scenario, settings.seed, settings.flight, settings.contact_slip,
                                    settings.tuning.sim));
  ExecutorConfig executor_config = settings.tuning.mission.executor;
  if (settings.contact_feedback) {
    executor_config.follower.contact_feedback.edge = [&loaded](const ContactPoint& contact) {
      return contact_edge_in(loaded.map, contact);
    };
  }
  configure_executor(settings.flight, loaded.map, executor_config);
  Executor executor(sim.limits(), sim.telemetry_period(), executor_config);

  start = std::chrono::steady_clock::now();
  FlightRecord record;
  ClearanceRecord clearance(scenario.uav);
  FlightTrace trace(settings.flight.trace);
  executor.take_off();
  const ExecutionResult take_off = fly_activity(sim, executor);
  ExecutionResult flight = take_off;
  if (take_off.outcome == ExecutionOutcome::kCompleted) {
    const auto observe = [&](const Telemetry& telemetry, const FollowerStatus& status) {
      const Vec3& truth = sim.true_position();
      const bool on_path = status.waypoint >= 1 && !status.finished;
      clearance.add(sim, sim.telemetry_period());  // from take-off on, hold included
      if (on_path) {
        if (record.path_start_time < 0.0) record.path_start_time = telemetry.time;
        record.cross_track.add(cross_track_error(truth, path.waypoints));
        record.localization.add((status.estimate - truth).norm());
        record.trajectory.push_back(truth);
      }
      if (status.finished) {
        if (record.path_end_time < 0.0) record.path_end_time = telemetry.time;
        if (telemetry.time - record.path_end_time >= settings.settle) {
          record.hold_truth_sum += truth;
          record.hold_estimate_sum += status.estimate;
          ++record.hold_samples;
        }
      }
      if (status.used_position_in_cone) ++record.cone_ticks;
      record.max_follower_contacts = std::max(record.max_follower_contacts, status.contact_count);
      trace.add(telemetry, status, sim);
    };
    executor.follow(plan.waypoints, view_target, settings.hold);
    flight = fly_activity(sim, executor, observe);
  }
  const double fly_ms = milliseconds_since(start);

  const std::size_t collisions = count_events(sim, SimEvent::Kind::kCollision);
  nlohmann::json hold = nullptr;
  if (record.hold_samples > 0) {
    const double samples = static_cast<double>(record.hold_samples);
    const Vec3 mean_truth = record.hold_truth_sum / samples;
    const Vec3 mean_estimate = record.hold_estimate_sum / samples;
    hold = {{"duration_s", samples * sim.telemetry_period()},
            {"settle_s", settings.settle},
            {"mean_position", json_of(mean_truth)},
            {"position_error_m", (mean_truth - path.waypoints.back()).norm()},
            {"mean_estimate", json_of(mean_estimate)},
            {"localization_error_m", (mean_estimate - mean_truth).norm()}};
  }
  const double duration = record.path_start_time >= 0.0 && record.path_end_time >= 0.0
                              ? record.path_end_time - record.path_start_time
                              : 0.0;
  PathFlightResult out;
  out.report = {
      {"scenario", scenario.name},
      {"path", path.source},
      {"waypoints", path.waypoints.size()},
      {"primitive",
       settings.flight.primitive == PrimitiveKind::kPosition ? "position" : "velocity"},
      {"localization", localization_name(settings.flight.localization)},
      {"tension_n",
       {{"simulated", settings.flight.sim_tension},
        {"estimated", executor.tension().horizontal_tension()},
        {"samples", executor.tension().samples_used()}}},
      {"seed", settings.seed},
      {"contact_feedback", settings.contact_feedback},
      {"wander_radius_m", settings.flight.wander_radius},
      {"completed", flight.outcome == ExecutionOutcome::kCompleted},
      {"outcome", to_string(flight.outcome)},
      {"reason", flight.reason},
      {"waypoints_reached", flight.waypoints_reached},
      {"duration_s", duration},
      {"cross_track_error_m",
       {{"mean", record.cross_track.mean()}, {"max", record.cross_track.max}}},
      {"localization_error_m",
       {{"mean", record.localization.mean()}, {"max", record.localization.max}}},
      {"smoothness_deg",
       rad_to_deg(trajectory_smoothness(record.trajectory, settings.smoothness_step))},
      {"smoothness_step_m", settings.smoothness_step},
      {"contacts",
       {{"planned_max", plan.max_contact_count},
        {"planned_events", plan.events.size()},
        {"formed", count_events(sim, SimEvent::Kind::kContactFormed)},
        {"released", count_events(sim, SimEvent::Kind::kContactReleased)},
        {"forbidden", count_events(sim, SimEvent::Kind::kForbiddenContact)}}},
      {"position_in_cone_ticks", record.cone_ticks},
      {"collisions", collisions},
      {"clearance", clearance.json()},
      {"hold", hold},
      {"events", events_json(sim)},
      {"simulated_s", sim.time()},
      {"timings_ms",
       {{"load", loaded.load_ms}, {"build", loaded.build_ms}, {"plan", plan_ms}, {"fly", fly_ms}}},
  };
  out.summary = fmt::format(
      "{}: {} ({} of {} waypoints), cross-track mean {:.3f} m max {:.3f} m, "
      "localization mean {:.3f} m, {} contacts formed, {} collisions, {:.1f} s flown "
      "in {:.0f} ms ({:.0f}x real time)",
      path.source, to_string(flight.outcome), flight.waypoints_reached, path.waypoints.size(),
      record.cross_track.mean(), record.cross_track.max, record.localization.mean(),
      count_events(sim, SimEvent::Kind::kContactFormed), collisions, sim.time(), fly_ms,
      sim.time() * 1000.0 / std::max(fly_ms, 1e-3));
  out.reason = flight.reason;
  return out;
}

}  // namespace tava
