#include "tava/assist/executor.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

namespace tava {

const char* to_string(ExecutionOutcome outcome) {
  switch (outcome) {
    case ExecutionOutcome::kCompleted:
      return "completed";
    case ExecutionOutcome::kAborted:
      return "aborted";
    case ExecutionOutcome::kTimedOut:
      return "timed_out";
    case ExecutionOutcome::kNotFlying:
      return "not_flying";
    case ExecutionOutcome::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

namespace {

VehicleCommand to_vehicle_command(const FollowerCommand& command) {
  VehicleCommand out;
  out.length_rate = command.tether.length_rate;
  out.elevation_rate = command.tether.elevation_rate;
  out.azimuth_rate = command.tether.azimuth_rate;
  out.yaw_rate = command.view.yaw_rate;
  out.gimbal_rate = command.view.gimbal_rate;
  return out;
}

}  // namespace

void apply(const VehicleCommand& command, FlightRequest request, TetheredVehicle& vehicle) {
  vehicle.send(command);
  switch (request) {
    case FlightRequest::kNone:
      break;
    case FlightRequest::kTakeOff:
      vehicle.take_off();
      break;
    case FlightRequest::kLand:
      vehicle.land();
      break;
    case FlightRequest::kMotorStop:
      vehicle.motor_stop();
      break;
  }
}

Executor::Executor(const RateLimits& limits, double control_period, const ExecutorConfig& config)
    : limits_(limits), control_period_(control_period), config_(config), tension_(config.tension) {}

void Executor::start(Activity activity) {
  activity_ = activity;
  started_ = false;
  result_ = ExecutionResult{};
  follower_.reset();
}

void Executor::take_off() { start(Activity::kTakeOff); }

void Executor::land() { start(Activity::kLand); }

void Executor::hold(double seconds) {
  start(Activity::kHold);
  hold_seconds_ = seconds;
}

void Executor::follow(const std::vector<PlannedWaypoint>& path, const Vec3& view_target,
                      double hold_seconds) {
  start(Activity::kFollow);
  follower_.emplace(path, view_target, limits_, config_.follower);
  path_size_ = path.size();
  hold_seconds_ = hold_seconds;
  previous_sample_time_.reset();
  finished_ = false;
  holding_ = false;
  last_command_ = VehicleCommand{};
  last_status_ = follower_->status();
}

Executor::Input Executor::read(double now, const std::optional<Telemetry>& telemetry) {
  Input input;
  if (!telemetry) {
    input.stale_reason = "no telemetry yet";
    return input;
  }
  const double age = now - telemetry->time;
  if (!(age <= config_.telemetry_timeout)) {
    input.stale_reason = fmt::format("no telemetry for {:.2f} s", age);
    return input;
  }
  input.fresh = &*telemetry;
  last_state_ = telemetry->state;
  input.is_new = !last_sample_time_ || telemetry->time > *last_sample_time_;
  if (input.is_new) {
    // Only in flight does the lean balance the tether; perched, the attitude says nothing.
    if (telemetry->state == FlightState::kFlying) {
      const double dt = last_sample_time_ ? telemetry->time - *last_sample_time_ : 0.0;
      tension_.update(telemetry->attitude, telemetry->elevation, telemetry->azimuth, dt);
    }
    last_sample_time_ = telemetry->time;
  }
  return input;
}

ExecutorTick Executor::step(double now, const std::optional<Telemetry>& telemetry) {
  const Input input = read(now, telemetry);
  const bool first = !started_;
  if (first) result_.start_time = now;
  started_ = true;
  switch (activity_) {
    case Activity::kNone:
      return ExecutorTick{};
    case Activity::kTakeOff:
    case Activity::kLand:
      return step_state_change(now, input, first);
    case Activity::kFollow:
      return step_follow(now, input);
    case Activity::kHold:
      return step_hold(now, input);
  }
  return ExecutorTick{};
}

std::optional<ExecutionResult> Executor::interrupt(double now) {
  if (activity_ == Activity::kNone) return std::nullopt;
  if (!started_) result_.start_time = now;
  ExecutorTick ended = end(ExecutionOutcome::kInterrupted, "stopped by the operator", now, {});
  return std::move(ended.result);
}

ExecutorTick Executor::end(ExecutionOutcome outcome, std::string reason, double now,
                           ExecutorTick tick) {
  tick.command = VehicleCommand{};  // every end holds: the vehicle must not fly on meanwhile
  result_.outcome = outcome;
  result_.reason = std::move(reason);
  result_.end_time = now;
  tick.result = std::move(result_);
  activity_ = Activity::kNone;
  follower_.reset();
  return tick;
}

ExecutorTick Executor::step_state_change(double now, const Input& input, bool first) {
  const bool taking_off = activity_ == Activity::kTakeOff;
  const FlightState target = taking_off ? FlightState::kFlying : FlightState::kPerched;
  ExecutorTick tick;
  if (first) {
    // The request goes out on the first tick; only a later sample can show its effect.
    tick.request = taking_off ? FlightRequest::kTakeOff : FlightRequest::kLand;
  } else if (input.fresh && input.fresh->time > result_.start_time &&
             input.fresh->state == target) {
    return end(ExecutionOutcome::kCompleted, {}, now, std::move(tick));
  }
  const double timeout = taking_off ? config_.take_off_timeout : config_.land_timeout;
  if (last_state_ == FlightState::kMotorsStopped || now - result_.start_time > timeout) {
    return end(
        ExecutionOutcome::kNotFlying,
        fmt::format("{} did not {} within {:.0f} s ({})", taking_off ? "take-off" : "landing",
                    taking_off ? "reach the hover point" : "reach the platform", timeout,
                    to_string(last_state_)),
        now, std::move(tick));
  }
  return tick;
}

ExecutorTick Executor::step_hold(double now, const Input& input) {
  if (now - result_.start_time >= hold_seconds_) {
    return end(ExecutionOutcome::kCompleted, {}, now, ExecutorTick{});
  }
  if (input.fresh && input.fresh->state != FlightState::kFlying) {
    return end(ExecutionOutcome::kNotFlying,
               fmt::format("the vehicle is {}, not flying", to_string(input.fresh->state)), now,
               ExecutorTick{});
  }
  return ExecutorTick{};
}

ExecutorTick Executor::step_follow(double now, const Input& input) {
  ExecutorTick tick;
  if (input.fresh && !input.is_new) {
    // A tick between samples: the command of the last one still stands.
    tick.command = last_command_;
    tick.status = last_status_;
    return tick;
  }
  FollowerCommand command;
  std::string hold_reason;
  if (input.fresh) {
    const Telemetry& telemetry = *input.fresh;
    if (telemetry.state != FlightState::kFlying) {
      tick.status = last_status_;
      return end(ExecutionOutcome::kNotFlying,
                 fmt::format("the vehicle is {}, not flying", to_string(telemetry.state)), now,
                 std::move(tick));
    }
    const double previous = previous_sample_time_.value_or(telemetry.time - control_period_);
    const TetherReading reading{telemetry.arc_length, telemetry.elevation, telemetry.azimuth,
                                tension_.catenary_parameter()};
    const ViewAngles view{yaw_of(telemetry.attitude), telemetry.gimbal_pitch};
    command = follower_->tick(reading, view, telemetry.time - previous);
    previous_sample_time_ = telemetry.time;
    tick.status = follower_->status();
    const FollowerStatus& status = tick.status;
    result_.waypoints_reached = status.finished ? path_size_ : status.waypoint;
    hold_reason = status.holding ? status.hold_reason : std::string();
    if (!status.holding && config_.estimate_plausible &&
        !config_.estimate_plausible(status.estimate)) {
      hold_reason = fmt::format("the estimate ({:.2f}, {:.2f}, {:.2f}) is where the UAV cannot be",
                                status.estimate.x(), status.estimate.y(), status.estimate.z());
      command = FollowerCommand{};  // hold: never fly on a position that cannot be right
    }
    if (config_.fault) {
      if (std::string fault = config_.fault(telemetry, status); !fault.empty()) {
        return end(ExecutionOutcome::kAborted, std::move(fault), now, std::move(tick));
      }
    }
  } else {
    // Blind: hold where it is until samples come again, as on bad inputs.
    hold_reason = input.stale_reason;
    tick.status = last_status_;
    tick.status.holding = true;
    tick.status.hold_reason = hold_reason;
  }
  last_status_ = tick.status;
  if (!hold_reason.empty()) {
    if (!holding_) {
      holding_ = true;
      holding_since_ = now;
      spdlog::warn("executor holds: {}", hold_reason);
    }
    result_.holding_time += control_period_;
    if (now - holding_since_ > config_.bad_input_limit) {
      return end(ExecutionOutcome::kAborted,
                 fmt::format("inputs bad for {:.1f} s: {}", config_.bad_input_limit, hold_reason),
                 now, std::move(tick));
    }
  } else {
    holding_ = false;
  }
  const VehicleCommand out = to_vehicle_command(command);
  try {
    check_command(out, limits_);
  } catch (const CommandError& error) {
    return end(ExecutionOutcome::kAborted, fmt::format("command rejected: {}", error.what()), now,
               std::move(tick));
  }
  tick.command = out;
  last_command_ = out;

  if (tick.status.finished) {
    if (!finished_) {
      finished_ = true;
      finished_since_ = now;
    }
    if (now - finished_since_ >= hold_seconds_) {
      return end(ExecutionOutcome::kCompleted, {}, now, std::move(tick));
    }
  }
  if (now - result_.start_time > config_.path_timeout) {
    std::string reason = fmt::format("path not finished within {:.0f} s (at waypoint {} of {})",
                                     config_.path_timeout, tick.status.waypoint, path_size_);
    return end(ExecutionOutcome::kTimedOut, std::move(reason), now, std::move(tick));
  }
  return tick;
}

}  // namespace tava
