#include "tava/assist/mission.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "tava/core/error.hpp"

namespace tava {

const char* to_string(MissionOutcome outcome) {
  switch (outcome) {
    case MissionOutcome::kCompleted:
      return "completed";
    case MissionOutcome::kPartial:
      return "partial";
    case MissionOutcome::kReturnedOnFault:
      return "returned_on_fault";
    case MissionOutcome::kLandedInPlace:
      return "landed_in_place";
    case MissionOutcome::kNotFlying:
      return "not_flying";
  }
  return "unknown";
}

namespace {

// "5 collisions (a, b)": the count, then each object once, in the order first met.
std::string tally(const std::vector<std::string>& objects, const char* one, const char* many) {
  std::vector<std::string> distinct;
  for (const std::string& object : objects) {
    if (std::find(distinct.begin(), distinct.end(), object) == distinct.end()) {
      distinct.push_back(object);
    }
  }
  return fmt::format("{} {} ({})", objects.size(), objects.size() == 1 ? one : many,
                     fmt::join(distinct, ", "));
}

}  // namespace

std::string MissionSafety::reason() const {
  std::vector<std::string> parts;
  if (!collisions.empty()) parts.push_back(tally(collisions, "collision", "collisions"));
  if (!forbidden_contacts.empty()) {
    parts.push_back(tally(forbidden_contacts, "tether contact on an object that forbids it",
                          "tether contacts on objects that forbid them"));
  }
  return fmt::format("{}", fmt::join(parts, ", "));
}

const char* reported_outcome(MissionOutcome outcome, const MissionSafety& safety) {
  return safety.unsafe() ? "unsafe" : to_string(outcome);
}

namespace {

// The flown path back: the same waypoints with the same contact stacks, in reverse, so the
// tether unwraps its contacts in the order it wrapped them.
std::vector<PlannedWaypoint> reversed(const std::vector<PlannedWaypoint>& path, std::size_t from) {
  return {path.rbegin(), path.rend() - static_cast<std::ptrdiff_t>(from)};
}

// The last waypoint of the flown path where the tether runs straight from the reel.
std::size_t last_contact_free(const std::vector<PlannedWaypoint>& path) {
  for (std::size_t i = path.size(); i-- > 0;) {
    if (path[i].contact_count() == 0) return i;
  }
  return 0;
}

// One mission run: the state a run carries between legs.
class MissionRun {
 public:
  MissionRun(TetheredVehicle& vehicle, MissionPlanner& planner, const MissionConfig& config,
             const MissionObserver& observer)
      : planner_(planner),
        config_(config),
        observer_(observer),
        executor_(vehicle, with_faults()) {}

  MissionReport run(const std::vector<std::string>& tasks) {
    log(0.0, "take-off");
    const ExecutionResult take_off = executor_.take_off(observer_for(kNoLeg));
    if (take_off.outcome != ExecutionOutcome::kCompleted) {
      report_.outcome = MissionOutcome::kNotFlying;
      report_.reason = take_off.reason;
      log(take_off.end_time, "take-off failed: " + take_off.reason);
      return std::move(report_);
    }
    now_ = take_off.end_time;
    log(now_, "hovering above the platform");
    Vec3 look_at = config_.hover_point + Vec3::UnitX();
    bool all_served = true;
    for (const std::string& task : tasks) {
      if (!flown_.empty() && flown_.back().contact_count() > 0) {
        // The planner plans from a straight tether: first relax the contacts along the way
        // back to the last contact-free point of the flown path.
        const std::size_t keep = last_contact_free(flown_);
        if (!fly_back("retrace", keep, look_at)) return finish_on_fault();
        flown_.resize(keep + 1);
      }
      const Vec3 from = flown_.empty() ? config_.hover_point : flown_.back().position;
      MissionLegReport leg;
      leg.kind = "transit";
      leg.task = task;
      try {
        leg.route = planner_.plan_to(task, from);
        leg.planned = true;
      } catch (const InfeasibleError& error) {
        leg.reason = error.what();
        all_served = false;
        log(now_, fmt::format("{}: no safe plan: {}", task, leg.reason));
        report_.legs.push_back(std::move(leg));
        continue;
      }
      log(now_, fmt::format("{}: planned {} waypoints to ({:.2f}, {:.2f}, {:.2f}), risk {:.3f}",
                            task, leg.route.waypoints.size(), leg.route.viewpoint.x(),
                            leg.route.viewpoint.y(), leg.route.viewpoint.z(), leg.route.risk));
      look_at = leg.route.task_point;
      outbound_ = true;
      close_since_ = std::nan("");  // a new leg starts its collision-risk clock afresh
      leg.execution = executor_.follow(leg.route.waypoints, look_at, config_.view_hold_seconds,
                                       observer_for(report_.legs.size()));
      outbound_ = false;
      now_ = leg.execution.end_time;
      const std::size_t reached = leg.execution.outcome == ExecutionOutcome::kCompleted
                                      ? leg.route.waypoints.size()
                                      : leg.execution.waypoints_reached;
      append_flown(leg.route.waypoints, reached);
      const bool completed = leg.execution.outcome == ExecutionOutcome::kCompleted;
      leg.reason = leg.execution.reason;
      report_.legs.push_back(leg);
      if (!completed) {
        fault_ = fmt::format("{}: {}", task, leg.execution.reason);
        log(now_, "fault in transit to " + fault_);
        return finish_on_fault();
      }
      report_.tasks_served.push_back(task);
      log(now_, fmt::format("{}: held {:.0f} s with the camera on the task", task,
                            config_.view_hold_seconds));
    }
    if (!fly_back("return", 0, look_at)) return finish_on_fault();
    land();
    if (report_.landed) {
      report_.outcome = all_served ? MissionOutcome::kCompleted : MissionOutcome::kPartial;
      if (!all_served) report_.reason = "a task could not be planned";
    } else {
      report_.outcome = MissionOutcome::kLandedInPlace;
    }
    return std::move(report_);
  }

 private:
  ExecutorConfig with_faults() {
    ExecutorConfig config = config_.executor;
    config.fault = [this](const Telemetry& telemetry, const FollowerStatus& status) {
      return fault_of(telemetry, status);
    };
    return config;
  }

  // Faults are watched outbound only: the way back is the flown path, the known way out (the
  // tether may start it at its limit, and only gets shorter); the executor still holds on bad
  // or implausible inputs there.
  std::string fault_of(const Telemetry& telemetry, const FollowerStatus& status) {
    if (!outbound_) return {};
    if (std::isfinite(telemetry.arc_length) &&
        telemetry.arc_length > config_.max_tether_length - config_.tether_limit_margin) {
      return fmt::format("the tether is at its limit ({:.2f} m of {:.2f} m)", telemetry.arc_length,
                         config_.max_tether_length);
    }
    if (config_.clearance_at && !status.holding) {
      const double clearance = config_.clearance_at(status.estimate);
      if (clearance < config_.collision_risk_clearance) {
        if (std::isnan(close_since_)) close_since_ = telemetry.time;
        if (telemetry.time - close_since_ >= config_.collision_risk_seconds) {
          return fmt::format(
              "collision risk: the estimate ({:.2f}, {:.2f}, {:.2f}) has been "
              "{:.2f} m from obstacles for {:.1f} s",
              status.estimate.x(), status.estimate.y(), status.estimate.z(), clearance,
              config_.collision_risk_seconds);
        }
      } else {
        close_since_ = std::nan("");
      }
    }
    return {};
  }

  ExecutionObserver observer_for(std::size_t leg) const {
    if (!observer_) return {};
    return [this, leg](const Telemetry& telemetry, const FollowerStatus& status) {
      observer_(leg, telemetry, status);
    };
  }

  void append_flown(const std::vector<PlannedWaypoint>& route, std::size_t reached) {
    // The route starts where the flown path ends: that waypoint is on it already.
    const std::size_t first = flown_.empty() ? 0 : 1;
    for (std::size_t i = first; i < std::min(reached, route.size()); ++i) {
      flown_.push_back(route[i]);
    }
  }

  // Flies the flown path backwards down to waypoint `keep` (after a fault the UAV may be short
  // of the last flown waypoint, so even a one-waypoint path back is flown). False on a fault
  // (recorded).
  bool fly_back(const std::string& kind, std::size_t keep, const Vec3& look_at) {
    if (flown_.size() <= keep) return true;
    MissionLegReport leg;
    leg.kind = kind;
    leg.planned = true;
    leg.route.waypoints = reversed(flown_, keep);
    leg.route.viewpoint = flown_[keep].position;
    leg.route.task_point = look_at;
    log(now_, fmt::format("{}: {} waypoints back to ({:.2f}, {:.2f}, {:.2f})", kind,
                          leg.route.waypoints.size(), leg.route.viewpoint.x(),
                          leg.route.viewpoint.y(), leg.route.viewpoint.z()));
    leg.execution =
        executor_.follow(leg.route.waypoints, look_at, 0.0, observer_for(report_.legs.size()));
    now_ = leg.execution.end_time;
    leg.reason = leg.execution.reason;
    const bool completed = leg.execution.outcome == ExecutionOutcome::kCompleted;
    if (!completed) {
      // Whatever the first fault was, this one decides how the mission ends.
      return_failed_ = true;
      if (fault_.empty()) fault_ = fmt::format("{}: {}", kind, leg.execution.reason);
      log(now_, fmt::format("fault on the {}: {}", kind, leg.execution.reason));
    }
    report_.legs.push_back(std::move(leg));
    return completed;
  }

  void land() {
    const ExecutionResult landing = executor_.land(observer_for(kNoLeg));
    now_ = landing.end_time;
    report_.landed = landing.outcome == ExecutionOutcome::kCompleted;
    log(now_, report_.landed ? "landed on the platform" : "landing failed: " + landing.reason);
    if (!report_.landed && report_.reason.empty()) report_.reason = landing.reason;
  }

  // After a fault: hold, then return along the flown path and land; if the return fails too,
  // land from where it is (the vehicle reels in along its tether).
  MissionReport finish_on_fault() {
    report_.reason = fault_;
    const ExecutionResult held = executor_.hold(config_.fault_hold_seconds, observer_for(kNoLeg));
    now_ = held.end_time;
    log(now_, fmt::format("held {:.0f} s after the fault", config_.fault_hold_seconds));
    if (!return_failed_) {
      const Vec3 look_at =
          report_.legs.empty() ? config_.hover_point : report_.legs.back().route.task_point;
      fly_back("return", 0, look_at);
    }
    land();
    report_.outcome = return_failed_ || !report_.landed ? MissionOutcome::kLandedInPlace
                                                        : MissionOutcome::kReturnedOnFault;
    spdlog::warn("mission ended on a fault: {}", fault_);
    return std::move(report_);
  }

  void log(double time, std::string what) {
    spdlog::info("mission {:.1f} s: {}", time, what);
    report_.log.push_back({time, std::move(what)});
  }

  MissionPlanner& planner_;
  const MissionConfig& config_;
  const MissionObserver& observer_;
  Executor executor_;
  MissionReport report_;
  std::vector<PlannedWaypoint> flown_;  // hover point to where the UAV is, as planned
  std::string fault_;
  bool return_failed_ = false;
  bool outbound_ = false;  // flying a transit leg (faults are watched)
  double now_ = 0.0;
  double close_since_ = std::nan("");
};

}  // namespace

MissionExecutive::MissionExecutive(TetheredVehicle& vehicle, MissionPlanner& planner,
                                   const MissionConfig& config)
    : vehicle_(vehicle), planner_(planner), config_(config) {}

MissionReport MissionExecutive::run(const std::vector<std::string>& tasks,
                                    const MissionObserver& observer) {
  MissionRun run(vehicle_, planner_, config_, observer);
  return run.run(tasks);
}

}  // namespace tava
