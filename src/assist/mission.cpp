#include "tava/assist/mission.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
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
    case MissionOutcome::kReturnedOnCommand:
      return "returned_on_command";
    case MissionOutcome::kMotorsStopped:
      return "motors_stopped";
  }
  return "unknown";
}

const char* to_string(OperatorCommandKind kind) {
  switch (kind) {
    case OperatorCommandKind::kHold:
      return "hold";
    case OperatorCommandKind::kGo:
      return "go";
    case OperatorCommandKind::kReturn:
      return "return";
    case OperatorCommandKind::kLand:
      return "land";
    case OperatorCommandKind::kEmergencyStop:
      return "emergency_stop";
    case OperatorCommandKind::kClearEmergencyStop:
      return "clear_emergency_stop";
    case OperatorCommandKind::kMotorStop:
      return "motor_stop";
    case OperatorCommandKind::kAssist:
      return "assist";
    case OperatorCommandKind::kChooseViewpoint:
      return "choose_viewpoint";
  }
  return "unknown";
}

MissionRoute MissionPlanner::plan_view(const std::string& task, const ViewChoice& choice,
                                       const Vec3& from, const std::atomic<bool>& stop) {
  if (choice.kind != ViewChoice::Kind::kBest) {
    throw InfeasibleError("this planner flies to the best viewpoint only");
  }
  return plan_to(task, from, stop);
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
    out.route = planner.plan_view(request.task, request.choice, request.from, stop);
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
  if (pending_request_ != FlightRequest::kNone) {
    MissionTick tick;  // zero rates with it
    tick.request = pending_request_;
    pending_request_ = FlightRequest::kNone;
    return tick;
  }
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
  if (leg_) contacts_ = executed.status.contact_count;
  if (executed.result) on_done(*executed.result);
  return tick;
}

bool MissionExecutive::airborne() const {
  switch (phase_) {
    case Phase::kPlanning:
    case Phase::kTransit:
    case Phase::kRetrace:
    case Phase::kReturn:
    case Phase::kFaultHold:
    case Phase::kOperatorHold:
    case Phase::kEmergencyStop:
      return true;
    case Phase::kStart:
    case Phase::kTakingOff:
    case Phase::kLanding:
    case Phase::kDone:
      return false;
  }
  return false;
}

void MissionExecutive::interrupt() {
  interrupted_ = phase_;
  const std::optional<ExecutionResult> stopped = executor_.interrupt(now_);
  if (phase_ == Phase::kPlanning) plan_request_.reset();  // the loop stops the search
  if (!leg_ || !stopped) return;
  const std::vector<PlannedWaypoint>& route = leg_->route.waypoints;
  const std::size_t reached = std::min(stopped->waypoints_reached, route.size());
  if (phase_ == Phase::kTransit) append_flown(route, reached);
  // The rest: from the last waypoint reached (where the UAV flies from) to the end.
  MissionLegReport rest = *leg_;
  const std::size_t from = std::min(std::max<std::size_t>(reached, 1) - 1, route.size() - 1);
  rest.route.waypoints.assign(route.begin() + static_cast<std::ptrdiff_t>(from), route.end());
  finish_leg(*stopped);
  resume_leg_ = std::move(rest);
}

void MissionExecutive::resume() {
  phase_ = interrupted_;
  switch (interrupted_) {
    case Phase::kPlanning:
      request_plan();
      return;
    case Phase::kTransit:
    case Phase::kRetrace:
    case Phase::kReturn:
      leg_ = std::move(resume_leg_);
      resume_leg_.reset();
      log(now_,
          fmt::format("{}: on again, {} waypoints left", leg_->kind, leg_->route.waypoints.size()));
      close_ = false;
      executor_.follow(leg_->route.waypoints, look_at_,
                       interrupted_ == Phase::kTransit ? config_.view_hold_seconds : 0.0);
      return;
    case Phase::kFaultHold:
      start_fault_hold();
      return;
    default:
      // Nothing was under way (held after an emergency stop from a hold): hold on.
      phase_ = Phase::kOperatorHold;
      executor_.hold(std::numeric_limits<double>::infinity());
      return;
  }
}

CommandAnswer MissionExecutive::command(const OperatorCommand& command, double now) {
  now_ = std::max(now_, now);
  const char* name = to_string(command.kind);
  const auto refuse = [&](std::string why) {
    log(now_, fmt::format("{} refused: {}", name, why));
    return CommandAnswer{false, std::move(why)};
  };
  const auto accept = [&](std::string what) {
    log(now_, fmt::format("{}: {}", name, what));
    return CommandAnswer{true, std::move(what)};
  };
  const auto not_airborne = [&]() -> std::string {
    switch (phase_) {
      case Phase::kStart:
        return "not flying yet";
      case Phase::kTakingOff:
        return "taking off: the vehicle climbs on its own; command it once it hovers";
      case Phase::kLanding:
        return "landing: the vehicle reels in on its own";
      default:
        return "the mission has ended";
    }
  };
  const auto unserved = [&] {
    return next_task_ < tasks_.size() || interrupted_ == Phase::kPlanning ||
           interrupted_ == Phase::kTransit || interrupted_ == Phase::kRetrace;
  };
  const auto hold_here = [&] {
    if (phase_ != Phase::kOperatorHold && phase_ != Phase::kEmergencyStop) interrupt();
    executor_.hold(std::numeric_limits<double>::infinity());
  };
  if (phase_ == Phase::kDone) return refuse("the mission has ended");
  switch (command.kind) {
    case OperatorCommandKind::kMotorStop: {
      if (!command.confirmed) return refuse("motor stop needs confirmation: the UAV falls");
      if (airborne()) interrupt();
      executor_.interrupt(now_);
      plan_request_.reset();
      pending_request_ = FlightRequest::kMotorStop;
      phase_ = Phase::kDone;
      report_.outcome = MissionOutcome::kMotorsStopped;
      report_.reason = "the operator stopped the motors";
      return accept("motors off");
    }
    case OperatorCommandKind::kEmergencyStop:
      if (phase_ == Phase::kEmergencyStop) return accept("stopped already");
      if (!airborne()) return refuse(not_airborne());
      hold_here();
      phase_ = Phase::kEmergencyStop;
      return accept("holding on zero rates until cleared");
    case OperatorCommandKind::kClearEmergencyStop:
      if (phase_ != Phase::kEmergencyStop) return refuse("no emergency stop to clear");
      phase_ = Phase::kOperatorHold;
      return accept("cleared; holding until go, return or land");
    case OperatorCommandKind::kHold:
      if (phase_ == Phase::kEmergencyStop) return refuse("emergency stop: clear it first");
      if (phase_ == Phase::kOperatorHold) return accept("holding already");
      if (!airborne()) return refuse(not_airborne());
      hold_here();
      phase_ = Phase::kOperatorHold;
      return accept("holding on zero rates");
    case OperatorCommandKind::kGo:
      if (phase_ == Phase::kEmergencyStop) return refuse("emergency stop: clear it first");
      if (phase_ != Phase::kOperatorHold) return refuse("not holding");
      resume();
      return accept("going on");
    case OperatorCommandKind::kReturn: {
      if (phase_ == Phase::kEmergencyStop) return refuse("emergency stop: clear it first");
      if (!airborne()) return refuse(not_airborne());
      if (phase_ == Phase::kReturn) return accept("returning already");
      if (phase_ != Phase::kOperatorHold) interrupt();
      if (interrupted_ == Phase::kReturn) {
        resume();
        return accept("returning");
      }
      if (unserved()) all_served_ = false;
      called_back_ = true;
      next_task_ = tasks_.size();
      resume_leg_.reset();
      if (!start_fly_back(Phase::kReturn, 0)) start_landing();
      return accept("returning along the flown path");
    }
    case OperatorCommandKind::kLand: {
      if (phase_ == Phase::kEmergencyStop) return refuse("emergency stop: clear it first");
      if (!airborne()) return refuse(not_airborne());
      if (contacts_ > 0) {
        return refuse(fmt::format(
            "the tether wraps {} contact{}: reeling in would drag the UAV into {}; return first",
            contacts_, contacts_ == 1 ? "" : "s", contacts_ == 1 ? "it" : "them"));
      }
      if (phase_ != Phase::kOperatorHold) interrupt();
      if (unserved()) all_served_ = false;
      landed_on_command_ = true;
      next_task_ = tasks_.size();
      resume_leg_.reset();
      start_landing();
      return accept("landing from where it is");
    }
    case OperatorCommandKind::kAssist:
    case OperatorCommandKind::kChooseViewpoint: {
      if (phase_ == Phase::kEmergencyStop) return refuse("emergency stop: clear it first");
      if (!airborne()) return refuse(not_airborne());
      const Phase doing = phase_ == Phase::kOperatorHold ? interrupted_ : phase_;
      if (doing == Phase::kReturn || doing == Phase::kFaultHold) {
        return refuse("returning: the tasks were given up");
      }
      const bool assist = command.kind == OperatorCommandKind::kAssist;
      if (assist) {
        const std::string problem =
            config_.task_problem ? config_.task_problem(command.task) : std::string();
        if (!problem.empty()) return refuse(problem);
      } else {
        const ViewChoice& view = command.view;
        if (doing != Phase::kPlanning && doing != Phase::kTransit && doing != Phase::kRetrace) {
          return refuse("no task under way to choose a viewpoint for");
        }
        if (view.kind == ViewChoice::Kind::kBest) return refuse("choose a runner-up or a point");
        if (view.kind == ViewChoice::Kind::kRunnerUp &&
            (view.runner_up == 0 || view.runner_up > config_.runners_up)) {
          return refuse(fmt::format("a plan ranks runners-up 1 to {}", config_.runners_up));
        }
        if (view.kind == ViewChoice::Kind::kManual && config_.viewpoint_problem) {
          const std::string problem = config_.viewpoint_problem(view.viewpoint);
          if (!problem.empty()) {
            return refuse(fmt::format("the viewpoint ({:.2f}, {:.2f}, {:.2f}) {}",
                                      view.viewpoint.x(), view.viewpoint.y(), view.viewpoint.z(),
                                      problem));
          }
        }
      }
      // The task under way (relaxed for, planned, flown to or held on) is given up for the new
      // one: the operator's choice, not a task the mission failed (the outcome stays completed).
      if (assist &&
          (doing == Phase::kRetrace || doing == Phase::kPlanning || doing == Phase::kTransit)) {
        log(now_, fmt::format("{}: given up for {}", task_, command.task));
      }
      if (assist) task_ = command.task;
      choice_ = assist ? ViewChoice{} : command.view;
      std::string what = fmt::format("serving {} now", task_);
      if (!assist && command.view.kind == ViewChoice::Kind::kRunnerUp) {
        what = fmt::format("re-planning {} to runner-up {}", task_, command.view.runner_up);
      } else if (!assist) {
        what = fmt::format("re-planning {} to ({:.2f}, {:.2f}, {:.2f})", task_,
                           command.view.viewpoint.x(), command.view.viewpoint.y(),
                           command.view.viewpoint.z());
      }
      if (doing == Phase::kRetrace) {
        // The contacts are being relaxed for a plan: that goes on, and the plan is the new one.
        if (phase_ == Phase::kOperatorHold) resume();
        return accept(what + " once the tether's contacts are relaxed");
      }
      if (phase_ != Phase::kOperatorHold) interrupt();
      resume_leg_.reset();
      plan_from_here();
      return accept(what);
    }
  }
  return refuse("unknown command");
}

void MissionExecutive::plan_done(PlanAnswer answer) {
  if (!plan_request_ || answer.id != plan_request_->id) return;
  plan_request_.reset();
  const bool chosen = choice_.kind != ViewChoice::Kind::kBest;
  choice_ = ViewChoice{};
  if (!answer.route && chosen) {
    log(now_, fmt::format("{}: no safe plan to the chosen viewpoint: {}; planning the best one",
                          task_, answer.reason));
    request_plan();
    return;
  }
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
    case Phase::kOperatorHold:
    case Phase::kEmergencyStop:
      // The hold ended itself: the vehicle is not flying any more.
      phase_ = Phase::kDone;
      report_.outcome = MissionOutcome::kLandedInPlace;
      report_.reason = result.reason;
      log(now_, "holding ended: " + result.reason);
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
  choice_ = ViewChoice{};
  plan_from_here();
}

void MissionExecutive::plan_from_here() {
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
  plan_request_ = PlanRequest{++plan_ids_, task_, from, now_, choice_};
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
  } else if (called_back_) {
    report_.outcome = MissionOutcome::kReturnedOnCommand;
    report_.reason = "the operator called it back";
  } else if (landed_on_command_) {
    report_.outcome = MissionOutcome::kLandedInPlace;
    report_.reason = "landed from where it was on the operator's command";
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
