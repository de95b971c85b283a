// The executor: flies a planned path on a tethered vehicle, closing the loop on tether-based
// localization only ([Xiao2018plan: the shifting-origin executor]). It sees the vehicle through
// TetheredVehicle, never the simulator, and holds position when its inputs go bad.
#pragma once

#include <functional>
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
  // Where the UAV can possibly be (e.g. inside the map, outside obstacles). An estimate
  // outside it means localization has failed (a contact that formed elsewhere than planned):
  // the executor holds, as on bad telemetry. Empty: every estimate is plausible.
  std::function<bool(const Vec3&)> estimate_plausible;
  // A fault the caller watches for on every tick (e.g. the tether at its limit): a non-empty
  // answer makes the executor hold (zero rates) and return kAborted with it at once. Empty:
  // none.
  std::function<std::string(const Telemetry&, const FollowerStatus&)> fault;
  double land_timeout = 120.0;  // seconds for the vehicle to report kPerched after land()
  // The free-body tension estimate, fed every telemetry sample the executor reads; the
  // two-ended localization model reads its catenary parameter.
  TensionEstimateConfig tension;
};

enum class ExecutionOutcome {
  kCompleted,  // every waypoint reached (and the hold, if any, done)
  kAborted,    // inputs stayed bad, or the vehicle rejected a command
  kTimedOut,   // the path took longer than path_timeout
  kNotFlying,  // the vehicle was not in a state to fly (e.g. take-off failed)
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

// Called after every control tick with the telemetry used and the follower's status.
using ExecutionObserver = std::function<void(const Telemetry&, const FollowerStatus&)>;

class Executor {
 public:
  Executor(TetheredVehicle& vehicle, const ExecutorConfig& config);

  // Takes off and waits until the vehicle reports kFlying.
  ExecutionResult take_off(const ExecutionObserver& observer = {});
  // Flies `path` with the camera on `view_target`, then keeps the last waypoint for
  // `hold_seconds`. The path comes from plan_contacts (each waypoint with its contacts).
  ExecutionResult follow(const std::vector<PlannedWaypoint>& path, const Vec3& view_target,
                         double hold_seconds = 0.0, const ExecutionObserver& observer = {});
  // Sends zero rates (the vehicle holds its tether angles and length) for `seconds`.
  ExecutionResult hold(double seconds, const ExecutionObserver& observer = {});
  // Lands (the vehicle reels in along its tether) and waits until it reports kPerched.
  ExecutionResult land(const ExecutionObserver& observer = {});

  // The tension estimate so far (it persists across calls: one tether, one flight).
  const TensionEstimator& tension() const { return tension_; }

 private:
  // The vehicle's next telemetry sample, fed to the tension estimate.
  Telemetry next_telemetry();
  // Sends `request` and waits until the vehicle reports `target`: kNotFlying with "`what` did
  // not `goal` within `timeout` s" when it does not, or its motors stop.
  ExecutionResult change_state(const std::function<void()>& request, FlightState target,
                               const char* what, const char* goal, double timeout,
                               const ExecutionObserver& observer);

  TetheredVehicle& vehicle_;
  ExecutorConfig config_;
  TensionEstimator tension_;
  double last_telemetry_time_ = 0.0;
  bool has_telemetry_ = false;
};

}  // namespace tava
