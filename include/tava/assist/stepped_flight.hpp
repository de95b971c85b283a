// Flying in simulated time: the loop that steps a SteppedVehicle (the simulator) and the
// executor or mission on one clock, the vehicle's. Planning is answered at once, between two
// ticks, so the clock waits for the planner and a seed always gives the same flight.
#pragma once

#include "tava/assist/executor.hpp"
#include "tava/assist/mission.hpp"
#include "tava/vehicle/tethered_vehicle.hpp"

namespace tava {

// Steps `executor` through the activity it was given last (take_off, follow, hold or land),
// one telemetry period at a time, and returns its result.
ExecutionResult fly_activity(SteppedVehicle& vehicle, Executor& executor,
                             const ExecutionObserver& observer = {});

// Steps `mission` until it has landed or given up, answering its plan requests with `planner`,
// and returns its report.
MissionReport fly_mission(SteppedVehicle& vehicle, MissionPlanner& planner,
                          MissionExecutive& mission, const MissionObserver& observer = {});

}  // namespace tava
