#include "tava/assist/stepped_flight.hpp"

namespace tava {

ExecutionResult fly_activity(SteppedVehicle& vehicle, Executor& executor,
                             const ExecutionObserver& observer) {
  while (true) {
    vehicle.advance();
    const std::optional<Telemetry> telemetry = vehicle.latest_telemetry();
    ExecutorTick tick = executor.step(vehicle.time(), telemetry);
    apply(tick.command, tick.request, vehicle);
    if (observer && telemetry) observer(*telemetry, tick.status);
    if (tick.result) return std::move(*tick.result);
  }
}

MissionReport fly_mission(SteppedVehicle& vehicle, MissionPlanner& planner,
                          MissionExecutive& mission, const MissionObserver& observer) {
  while (!mission.finished()) {
    vehicle.advance();
    const std::optional<Telemetry> telemetry = vehicle.latest_telemetry();
    const MissionTick tick = mission.step(vehicle.time(), telemetry);
    apply(tick.command, tick.request, vehicle);
    if (observer && telemetry) observer(tick.leg, *telemetry, tick.status);
    while (mission.plan_request()) mission.plan_done(answer(planner, *mission.plan_request()));
  }
  return mission.report();
}

}  // namespace tava
