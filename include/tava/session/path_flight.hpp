// A waypoint path flown in the simulator, composed as every front end composes it: the path's
// tether contacts planned, the simulator and the executor configured from the scenario and the
// flight settings, the flight stepped in simulated time, and the report against the
// simulator's ground truth (docs/formats.md, "tava fly").
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "tava/scenario/tuning.hpp"
#include "tava/session/checked_path.hpp"
#include "tava/session/flight_setup.hpp"
#include "tava/session/loaded_map.hpp"

namespace tava {

struct PathFlightSettings {
  std::string task;  // the task the camera looks at; empty: the scenario's first
  std::uint64_t seed = 1;
  double hold = 0.0;             // seconds to hold at the last waypoint
  double settle = 0.0;           // seconds of the hold its statistics leave out (the UAV settling)
  FlightSettings flight;         // primitive, localization, hover wander, tensions, trace
  double smoothness_step = 0.5;  // m: the trajectory resampled this often for its smoothness
  bool contact_slip = true;      // contacts slip along their edges in the simulator
  bool contact_feedback = true;  // the follower moves contacts along their edges
  Tuning tuning;                 // the executor's, the follower's and the simulator's settings
};

struct PathFlightResult {
  nlohmann::json report;  // docs/formats.md, "tava fly"
  std::string summary;    // one line for a person
  std::string reason;     // why the flight did not complete, when it did not
};

// Flies `path`. InputError for an unknown task; UsageError when the trace cannot be written.
PathFlightResult fly_path(const LoadedMap& loaded, const CheckedPath& path,
                          const PathFlightSettings& settings);

}  // namespace tava
