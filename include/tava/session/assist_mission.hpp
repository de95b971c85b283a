// The autonomous mission in the simulator, composed as every front end composes it: the
// scenario's planner (ScenarioPlanner), the simulator behind a fault-injecting link, the
// executor and mission configured from the scenario, flown by the live control loop (plans on
// their own thread), and the report against the simulator's ground truth (docs/formats.md,
// "tava assist").
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tava/assist/mission.hpp"
#include "tava/core/error.hpp"
#include "tava/scenario/tuning.hpp"
#include "tava/session/flight_setup.hpp"
#include "tava/session/loaded_map.hpp"
#include "tava/session/planning_setup.hpp"
#include "tava/sim/fault_injection.hpp"

namespace tava {

struct AssistSettings {
  std::vector<std::string> tasks;          // served in this order
  std::map<std::string, Vec3> viewpoints;  // a task's manual viewpoint; the rest by utility
  std::vector<TelemetryOutage> outages;    // link losses to inject
  std::uint64_t seed = 1;                  // the simulator's
  double view_hold = MissionConfig{}.view_hold_seconds;  // seconds on each task
  FlightSettings flight;  // primitive, localization, wander, tensions, trace
  bool figure = false;    // draw the mission figure
  // The loop's clock: 0, simulated time, as fast as it runs (the clock waits for each plan, so
  // a seed gives the same flight); above 0, the wall clock at this speed-up (1: real time),
  // planning while the vehicle holds.
  double speed = 0.0;
  double max_duration = 0.0;           // seconds of the clock after which the run stops; 0: none
  std::vector<TimedCommand> commands;  // operator commands at times of the clock
  SelectionConfig selection;           // how each task's viewpoint is chosen
  std::string record;                  // MCAP file of the live bus; empty: no recording
  Tuning tuning;  // loop, recorder, mission, executor, follower and simulator settings
};

struct AssistResult {
  nlohmann::json report;  // docs/formats.md, "tava assist"
  std::string figure;     // SVG, when asked for
  // kOk; kInfeasible when a task had no safe plan; kUnsafe when the airframe touched an
  // obstacle or the tether wrapped an object that forbids it (whatever the executive made of
  // it).
  ExitCode exit_code = ExitCode::kOk;
  std::string summary;  // one line for a person
  std::string reason;   // what went wrong, when something did
};

// The mission's configuration for the scenario: `base` (a tuning file's, or the defaults)
// with the hover point, tether length, view hold, the executor from `flight`, contact feedback
// from the map's edges, the collision-risk fault on the distance field less the flight
// tolerance, and the checks of the operator's tasks and viewpoints. `setup` must outlive it.
MissionConfig mission_config_for(const PlanningSetup& setup, const FlightSettings& flight,
                                 double view_hold, const MissionConfig& base = {});

// Flies the mission. InputError (before anything flies) for an unknown task or a manual
// viewpoint outside the map or within the UAV's radius of an obstacle; UsageError when the trace
// or the recording cannot be written. A recording that fails in flight (a full disk) stops with
// the error in the report's "recording"; the flight goes on.
AssistResult fly_assist_mission(const PlanningSetup& setup, const AssistSettings& settings);

}  // namespace tava
