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

// The kind of a leg flown back along the flown path.
const char* fly_back_kind(bool retrace) { return retrace ? "retrace" : "return"; }

}  // namespace

PlanAnswer answer(MissionPlanner& planner, const PlanRequest& request,
                  const std::atomic<bool>& stop) {
  PlanAnswer out;
  out.id = request.id;
  try {
    out.route = planner.plan_to(request.task, request.from, stop);
  } catch (const InfeasibleError& error) {
    out.reason = error.what();
  }
  return out;
}

MissionExecutive::MissionExecutive(const RateLimits& limits, double control_period,
                                   const MissionConfig& config, std::vector<std::string> tasks)
    : config_(config), tasks_(std::move(tasks)), executor_(limits, control_period, [this] {
        ExecutorConfig executor = config_.executor;
        executor.fault = [this](const Telemetry& telemetry, const FollowerStatus& status) {
          return fault_of(telemetry, status);
        };
        return executor;
      }()) {}

MissionTick MissionExecutive::step(double now, const std::optional<Telemetry>& telemetry) {
  now_ = now;
  if (phase_ == Phase::kStart) {
    log(now, "take-off");
    phase_ = Phase::kTakingOff;
    executor_.take_off();
  }
  if (phase_ == Phase::kPlanning && plan_request_ &&
      now - plan_request_->requested_at > config_.plan_deadline) {
    plan_request_.reset();
    skip_task(fmt::format("no plan within the {:.1f} s deadline", config_.plan_deadline));
  }
  const ExecutorTick executed = executor_.step(now, telemetry);
  MissionTick tick;
  tick.command = executed.command;
  tick.request = executed.request;
  tick.status = executed.status;
  tick.leg = leg_ ? report_.legs.size() : kNoLeg;
  if (executed.result) on_done(*executed.result);
  return tick;
}

void MissionExecutive::plan_done(PlanAnswer answer) {
  if (!plan_request_ || answer.id != plan_request_->id) return;
  plan_request_.reset();
  if (!answer.route) {
    skip_task(std::move(answer.reason));
    return;
  }
  start_transit(std::move(*answer.route));
}

void MissionExecutive::on_done(const ExecutionResult& result) {
  const bool completed = result.outcome == ExecutionOutcome::kCompleted;
  switch (phase_) {
    case Phase::kTakingOff:
      if (!completed) {
        report_.outcome = MissionOutcome::kNotFlying;
        report_.reason = result.reason;
        log(now_, "take-off failed: " + result.reason);
        phase_ = Phase::kDone;
        return;
      }
      log(now_, "hovering above the platform");
      look_at_ = config_.hover_point + Vec3::UnitX();
      next_task();
      return;
    case Phase::kTransit: {
      const std::vector<PlannedWaypoint>& route = leg_->route.waypoints;
      append_flown(route, completed ? route.size() : result.waypoints_reached);
      finish_leg(result);
      if (!completed) {
        fault_ = fmt::format("{}: {}", task_, result.reason);
        log(now_, "fault in transit to " + fault_);
        start_fault_hold();
        return;
      }
      report_.tasks_served.push_back(task_);
      log(now_, fmt::format("{}: held {:.0f} s with the camera on the task", task_,
                            config_.view_hold_seconds));
      next_task();
      return;
    }
    case Phase::kRetrace:
    case Phase::kReturn: {
      const bool retrace = phase_ == Phase::kRetrace;
      finish_leg(result);
      if (!completed) {
        // Whatever the first fault was, this one decides how the mission ends.
        return_failed_ = true;
        if (fault_.empty()) fault_ = fmt::format("{}: {}", fly_back_kind(retrace), result.reason);
        log(now_, fmt::format("fault on the {}: {}", fly_back_kind(retrace), result.reason));
        if (on_fault_) {
          start_landing();
        } else {
          start_fault_hold();
        }
        return;
      }
      if (!retrace) {
        start_landing();
        return;
      }
      flown_.resize(keep_ + 1);
      request_plan();
      return;
    }
    case Phase::kFaultHold:
      log(now_, fmt::format("held {:.0f} s after the fault", config_.fault_hold_seconds));
      if (return_failed_ || !start_fly_back(Phase::kReturn, 0)) start_landing();
      return;
    case Phase::kLanding:
      finish(result);
      return;
    case Phase::kStart:
    case Phase::kPlanning:
    case Phase::kDone:
      return;
  }
}

void MissionExecutive::next_task() {
  if (next_task_ == tasks_.size()) {
    if (!start_fly_back(Phase::kReturn, 0)) start_landing();
    return;
  }
  task_ = tasks_[next_task_++];
  // The planner plans from a straight tether: first relax the contacts along the way back to
  // the last contact-free point of the flown path.
  if (!flown_.empty() && flown_.back().contact_count() > 0 &&
      start_fly_back(Phase::kRetrace, last_contact_free(flown_))) {
    return;
  }
  request_plan();
}

void MissionExecutive::request_plan() {
  phase_ = Phase::kPlanning;
  const Vec3 from = flown_.empty() ? config_.hover_point : flown_.back().position;
  plan_request_ = PlanRequest{++plan_ids_, task_, from, now_};
}

void MissionExecutive::skip_task(std::string reason) {
  MissionLegReport leg;
  leg.kind = "transit";
  leg.task = task_;
  leg.reason = std::move(reason);
  all_served_ = false;
  log(now_, fmt::format("{}: no safe plan: {}", task_, leg.reason));
  report_.legs.push_back(std::move(leg));
  next_task();
}

void MissionExecutive::start_transit(MissionRoute route) {
  log(now_, fmt::format("{}: planned {} waypoints to ({:.2f}, {:.2f}, {:.2f}), risk {:.3f}", task_,
                        route.waypoints.size(), route.viewpoint.x(), route.viewpoint.y(),
                        route.viewpoint.z(), route.risk));
  look_at_ = route.task_point;
  close_ = false;  // a new leg starts its collision-risk clock afresh
  phase_ = Phase::kTransit;
  leg_.emplace();
  leg_->kind = "transit";
  leg_->task = task_;
  leg_->planned = true;
  leg_->route = std::move(route);
  executor_.follow(leg_->route.waypoints, look_at_, config_.view_hold_seconds);
}

bool MissionExecutive::start_fly_back(Phase kind, std::size_t keep) {
  // After a fault the UAV may be short of the last flown waypoint, so even a one-waypoint path
  // back is flown.
  if (flown_.size() <= keep) return false;
  const bool retrace = kind == Phase::kRetrace;
  leg_.emplace();
  leg_->kind = fly_back_kind(retrace);
  leg_->planned = true;
  leg_->route.waypoints = reversed(flown_, keep);
  leg_->route.viewpoint = flown_[keep].position;
  leg_->route.task_point = look_at_;
  log(now_, fmt::format("{}: {} waypoints back to ({:.2f}, {:.2f}, {:.2f})", leg_->kind,
                        leg_->route.waypoints.size(), leg_->route.viewpoint.x(),
                        leg_->route.viewpoint.y(), leg_->route.viewpoint.z()));
  keep_ = keep;
  phase_ = kind;
  executor_.follow(leg_->route.waypoints, look_at_, 0.0);
  return true;
}

void MissionExecutive::append_flown(const std::vector<PlannedWaypoint>& route,
                                    std::size_t reached) {
  // The route starts where the flown path ends: that waypoint is on it already.
  const std::size_t first = flown_.empty() ? 0 : 1;
  for (std::size_t i = first; i < std::min(reached, route.size()); ++i) {
    flown_.push_back(route[i]);
  }
}

void MissionExecutive::finish_leg(const ExecutionResult& result) {
  leg_->execution = result;
  leg_->reason = result.reason;
  report_.legs.push_back(std::move(*leg_));
  leg_.reset();
}

void MissionExecutive::start_fault_hold() {
  on_fault_ = true;
  report_.reason = fault_;
  phase_ = Phase::kFaultHold;
  executor_.hold(config_.fault_hold_seconds);
}

void MissionExecutive::start_landing() {
  phase_ = Phase::kLanding;
  executor_.land();
}

void MissionExecutive::finish(const ExecutionResult& landing) {
  phase_ = Phase::kDone;
  report_.landed = landing.outcome == ExecutionOutcome::kCompleted;
  log(now_, report_.landed ? "landed on the platform" : "landing failed: " + landing.reason);
  if (!report_.landed && report_.reason.empty()) report_.reason = landing.reason;
  if (on_fault_) {
    report_.outcome = return_failed_ || !report_.landed ? MissionOutcome::kLandedInPlace
                                                        : MissionOutcome::kReturnedOnFault;
    spdlog::warn("mission ended on a fault: {}", fault_);
  } else if (!report_.landed) {
    report_.outcome = MissionOutcome::kLandedInPlace;
  } else {
    report_.outcome = all_served_ ? MissionOutcome::kCompleted : MissionOutcome::kPartial;
    if (!all_served_) report_.reason = "a task could not be planned";
  }
}

// Faults are watched outbound only: the way back is the flown path, the known way out (the
// tether may start it at its limit, and only gets shorter); the executor still holds on bad or
// implausible inputs there.
std::string MissionExecutive::fault_of(const Telemetry& telemetry, const FollowerStatus& status) {
  if (phase_ != Phase::kTransit) return {};
  if (std::isfinite(telemetry.arc_length) &&
      telemetry.arc_length > config_.max_tether_length - config_.tether_limit_margin) {
    return fmt::format("the tether is at its limit ({:.2f} m of {:.2f} m)", telemetry.arc_length,
                       config_.max_tether_length);
  }
  if (config_.clearance_at && !status.holding) {
    const double clearance = config_.clearance_at(status.estimate);
    if (clearance < config_.collision_risk_clearance) {
      if (!close_) {
        close_ = true;
        close_since_ = telemetry.time;
      }
      if (telemetry.time - close_since_ >= config_.collision_risk_seconds) {
        return fmt::format(
            "collision risk: the estimate ({:.2f}, {:.2f}, {:.2f}) has been "
            "{:.2f} m from obstacles for {:.1f} s",
            status.estimate.x(), status.estimate.y(), status.estimate.z(), clearance,
            config_.collision_risk_seconds);
      }
    } else {
      close_ = false;
    }
  }
  return {};
}

void MissionExecutive::log(double time, std::string what) {
  spdlog::info("mission {:.1f} s: {}", time, what);
  report_.log.push_back({time, std::move(what)});
}

}  // namespace tava
