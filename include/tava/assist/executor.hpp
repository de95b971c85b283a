// The executor: flies a planned path on a tethered vehicle, closing the loop on tether-based
// localization only ([Xiao2018plan: the shifting-origin executor]). It is stepped by its caller
// once per control tick with the newest telemetry and answers with what to send; it never
// waits, never sees the vehicle itself, and holds (zero rates) when its inputs go bad or stale.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tava/tether/path_follower.hpp"
#include "tava/tether/tension.hpp"
#include "tava/vehicle/tethered_vehicle.hpp"

namespace tava {

struct ExecutorConfig {
  PathFollowerConfig follower;     // localization, primitive, acceptance, view control
  double take_off_timeout = 60.0;  // seconds to reach the hover point after take-off
  double path_timeout = 900.0;     // seconds for the whole path before giving up
  double bad_input_limit = 3.0;    // seconds of holding on bad inputs before aborting
  // Telemetry older than this is no telemetry: the executor holds on zero rates, seconds (five
  // samples at 20 Hz; a tick that sees no new but a fresh sample repeats its last command).
  double telemetry_timeout = 0.25;
  // Where the UAV can possibly be (e.g. inside the map, outside obstacles). An estimate
  // outside it means localization has failed (a contact that formed elsewhere than planned):
  // the executor holds, as on bad telemetry. Empty: every estimate is plausible.
  std::function<bool(const Vec3&)> estimate_plausible;
  // A fault the caller watches for on every tick (e.g. the tether at its limit): a non-empty
  // answer makes the executor hold (zero rates) and return kAborted with it at once. Empty:
  // none.
  std::function<std::string(const Telemetry&, const FollowerStatus&)> fault;
  double land_timeout = 120.0;  // seconds for the vehicle to report kPerched after land
  // The free-body tension estimate, fed every telemetry sample the executor reads; the
  // two-ended localization model reads its catenary parameter.
  TensionEstimateConfig tension;
};

enum class ExecutionOutcome {
  kCompleted,    // every waypoint reached (and the hold, if any, done)
  kAborted,      // inputs stayed bad, or the vehicle rejected a command
  kTimedOut,     // the path took longer than path_timeout
  kNotFlying,    // the vehicle was not in a state to fly (e.g. take-off failed)
  kInterrupted,  // the operator stopped it (Executor::interrupt)
};
const char* to_string(ExecutionOutcome outcome);

struct ExecutionResult {
  ExecutionOutcome outcome = ExecutionOutcome::kCompleted;
  std::string reason;       // why, when not completed
  double start_time = 0.0;  // vehicle time, seconds
  double end_time = 0.0;
  std::size_t waypoints_reached = 0;
  double holding_time = 0.0;  // seconds spent holding on bad inputs
};

// What the caller makes of the vehicle besides the rates of a tick.
enum class FlightRequest {
  kNone,
  kTakeOff,    // TetheredVehicle::take_off
  kLand,       // TetheredVehicle::land
  kMotorStop,  // TetheredVehicle::motor_stop
};

// One control tick's answer.
struct ExecutorTick {
  VehicleCommand command;  // to send this tick: zero unless a path is followed on good inputs
  FlightRequest request = FlightRequest::kNone;
  FollowerStatus status;  // the follower's while following (holding, and why, on stale input)
  std::optional<ExecutionResult> result;  // on the tick the activity ends (its rates are zero)
};

// Sends the tick's rates, then makes its request.
void apply(const VehicleCommand& command, FlightRequest request, TetheredVehicle& vehicle);

// Called after every control tick with the telemetry used and the follower's status.
using ExecutionObserver = std::function<void(const Telemetry&, const FollowerStatus&)>;

// One activity at a time: take-off, follow, hold or land. Starting one ends the one under way
// without a result. Between activities a step holds on zero rates.
class Executor {
 public:
  // `limits` are the vehicle's; `control_period` the seconds between steps (its telemetry
  // period).
  Executor(const RateLimits& limits, double control_period, const ExecutorConfig& config);

  // Takes off; done when a sample newer than the request says kFlying.
  void take_off();
  // Flies `path` with the camera on `view_target`, then keeps the last waypoint for
  // `hold_seconds`. The path comes from plan_contacts (each waypoint with its contacts).
  void follow(const std::vector<PlannedWaypoint>& path, const Vec3& view_target,
              double hold_seconds = 0.0);
  // Sends zero rates (the vehicle holds its tether angles and length) for `seconds`.
  void hold(double seconds);
  // Lands (the vehicle reels in along its tether); done when a sample says kPerched.
  void land();

  // One control tick at `now` (the loop's clock, the same as Telemetry::time) with the newest
  // sample, if any. Never waits.
  ExecutorTick step(double now, const std::optional<Telemetry>& telemetry);

  // Ends the activity under way at `now` and returns its result (kInterrupted; the next step
  // holds on zero rates); nothing when there is none.
  std::optional<ExecutionResult> interrupt(double now);

  bool busy() const { return activity_ != Activity::kNone; }
  // The tension estimate so far (it persists across activities: one tether, one flight).
  const TensionEstimator& tension() const { return tension_; }

 private:
  enum class Activity { kNone, kTakeOff, kFollow, kHold, kLand };
  // The sample of this tick, sorted by what it may be used for.
  struct Input {
    const Telemetry* fresh = nullptr;  // no older than telemetry_timeout
    bool is_new = false;               // and not seen by an earlier step
    std::string stale_reason;          // when not fresh
  };

  Input read(double now, const std::optional<Telemetry>& telemetry);
  void start(Activity activity);
  ExecutorTick end(ExecutionOutcome outcome, std::string reason, double now, ExecutorTick tick);
  ExecutorTick step_state_change(double now, const Input& input, bool first);
  ExecutorTick step_follow(double now, const Input& input);
  ExecutorTick step_hold(double now, const Input& input);

  RateLimits limits_;
  double control_period_;
  ExecutorConfig config_;
  TensionEstimator tension_;
  std::optional<double> last_sample_time_;          // of the newest sample any step has used
  FlightState last_state_ = FlightState::kPerched;  // in the newest fresh sample

  // The activity under way.
  Activity activity_ = Activity::kNone;
  bool started_ = false;  // stepped at least once (result_.start_time is its first tick)
  ExecutionResult result_;
  // Follow:
  std::optional<PathFollower> follower_;
  std::size_t path_size_ = 0;
  double hold_seconds_ = 0.0;
  std::optional<double> previous_sample_time_;  // of the follower's last tick
  double finished_since_ = 0.0;
  bool finished_ = false;
  double holding_since_ = 0.0;
  bool holding_ = false;
  VehicleCommand last_command_;
  FollowerStatus last_status_;
};

}  // namespace tava
