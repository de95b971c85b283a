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

Executor::Executor(TetheredVehicle& vehicle, const ExecutorConfig& config)
    : vehicle_(vehicle), config_(config), tension_(config.tension) {}

Telemetry Executor::next_telemetry() {
  Telemetry telemetry = vehicle_.wait_for_telemetry();
  // Only in flight does the lean balance the tether; perched, the attitude says nothing.
  if (telemetry.state == FlightState::kFlying) {
    const double dt = has_telemetry_ ? telemetry.time - last_telemetry_time_ : 0.0;
    tension_.update(telemetry.attitude, telemetry.elevation, telemetry.azimuth, dt);
  }
  last_telemetry_time_ = telemetry.time;
  has_telemetry_ = true;
  return telemetry;
}

ExecutionResult Executor::take_off(const ExecutionObserver& observer) {
  return change_state([this] { vehicle_.take_off(); }, FlightState::kFlying, "take-off",
                      "reach the hover point", config_.take_off_timeout, observer);
}

ExecutionResult Executor::change_state(const std::function<void()>& request, FlightState target,
                                       const char* what, const char* goal, double timeout,
                                       const ExecutionObserver& observer) {
  ExecutionResult result;
  Telemetry telemetry = next_telemetry();
  result.start_time = telemetry.time;
  request();
  const FollowerStatus idle;
  while (telemetry.state != target) {
    if (telemetry.state == FlightState::kMotorsStopped ||
        telemetry.time - result.start_time > timeout) {
      result.outcome = ExecutionOutcome::kNotFlying;
      result.reason = fmt::format("{} did not {} within {:.0f} s ({})", what, goal, timeout,
                                  to_string(telemetry.state));
      break;
    }
    telemetry = next_telemetry();
    if (observer) observer(telemetry, idle);
  }
  result.end_time = telemetry.time;
  return result;
}

ExecutionResult Executor::follow(const std::vector<PlannedWaypoint>& path, const Vec3& view_target,
                                 double hold_seconds, const ExecutionObserver& observer) {
  PathFollower follower(path, view_target, vehicle_.limits(), config_.follower);
  ExecutionResult result;
  Telemetry telemetry = next_telemetry();
  result.start_time = telemetry.time;
  double previous_time = telemetry.time - vehicle_.telemetry_period();
  double finished_since = std::nan("");
  double holding_since = std::nan("");
  const auto stop = [&](ExecutionOutcome outcome, std::string reason) {
    vehicle_.send(VehicleCommand{});  // zero rates: the vehicle holds where it is
    result.outcome = outcome;
    result.reason = std::move(reason);
    result.end_time = telemetry.time;
    return result;
  };
  while (true) {
    if (telemetry.state != FlightState::kFlying) {
      return stop(ExecutionOutcome::kNotFlying,
                  fmt::format("the vehicle is {}, not flying", to_string(telemetry.state)));
    }
    const TetherReading reading{telemetry.arc_length, telemetry.elevation, telemetry.azimuth,
                                tension_.catenary_parameter()};
    const ViewAngles view{yaw_of(telemetry.attitude), telemetry.gimbal_pitch};
    FollowerCommand command = follower.tick(reading, view, telemetry.time - previous_time);
    previous_time = telemetry.time;
    const FollowerStatus& status = follower.status();
    result.waypoints_reached = status.finished ? path.size() : status.waypoint;
    if (observer) observer(telemetry, status);

    std::string hold_reason = status.holding ? status.hold_reason : std::string();
    if (!status.holding && config_.estimate_plausible &&
        !config_.estimate_plausible(status.estimate)) {
      hold_reason = fmt::format("the estimate ({:.2f}, {:.2f}, {:.2f}) is where the UAV cannot be",
                                status.estimate.x(), status.estimate.y(), status.estimate.z());
      command = FollowerCommand{};  // hold: never fly on a position that cannot be right
    }
    if (config_.fault) {
      if (std::string fault = config_.fault(telemetry, status); !fault.empty()) {
        return stop(ExecutionOutcome::kAborted, std::move(fault));
      }
    }
    if (!hold_reason.empty()) {
      if (std::isnan(holding_since)) {
        holding_since = telemetry.time;
        spdlog::warn("executor holds: {}", hold_reason);
      }
      result.holding_time += vehicle_.telemetry_period();
      if (telemetry.time - holding_since > config_.bad_input_limit) {
        return stop(ExecutionOutcome::kAborted, fmt::format("inputs bad for {:.1f} s: {}",
                                                            config_.bad_input_limit, hold_reason));
      }
    } else {
      holding_since = std::nan("");
    }
    try {
      const VehicleCommand out = to_vehicle_command(command);
      check_command(out, vehicle_.limits());
      vehicle_.send(out);
    } catch (const CommandError& error) {
      return stop(ExecutionOutcome::kAborted, fmt::format("command rejected: {}", error.what()));
    }

    if (status.finished) {
      if (std::isnan(finished_since)) finished_since = telemetry.time;
      if (telemetry.time - finished_since >= hold_seconds) {
        // As every other end: the vehicle must not fly on while the next leg is planned.
        return stop(result.outcome, std::move(result.reason));
      }
    }
    if (telemetry.time - result.start_time > config_.path_timeout) {
      return stop(ExecutionOutcome::kTimedOut,
                  fmt::format("path not finished within {:.0f} s (at waypoint {} of {})",
                              config_.path_timeout, status.waypoint, path.size()));
    }
    telemetry = next_telemetry();
  }
}

ExecutionResult Executor::hold(double seconds, const ExecutionObserver& observer) {
  ExecutionResult result;
  Telemetry telemetry = next_telemetry();
  result.start_time = telemetry.time;
  const FollowerStatus idle;
  while (telemetry.time - result.start_time < seconds) {
    if (telemetry.state != FlightState::kFlying) {
      result.outcome = ExecutionOutcome::kNotFlying;
      result.reason = fmt::format("the vehicle is {}, not flying", to_string(telemetry.state));
      break;
    }
    vehicle_.send(VehicleCommand{});
    telemetry = next_telemetry();
    if (observer) observer(telemetry, idle);
  }
  result.end_time = telemetry.time;
  return result;
}

ExecutionResult Executor::land(const ExecutionObserver& observer) {
  return change_state([this] { vehicle_.land(); }, FlightState::kPerched, "landing",
                      "reach the platform", config_.land_timeout, observer);
}

}  // namespace tava
