// The contact events of a planned path, and where its plan failed, as JSON: what `tava tether
// contacts` and `tava risk eval` both report (docs/formats.md).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tava/map/voxel_map.hpp"
#include "tava/tether/contact_planner.hpp"

namespace tava {

// "push" or "pop".
const char* to_string(ContactEvent::Kind kind);

// Each event: kind, waypoint, line (of the waypoint in its file: `lines[waypoint]`), point,
// object (by name), depth.
nlohmann::json contact_events_json(const VoxelMap& map, const std::vector<int>& lines,
                                   const ContactPlan& plan);

// The error of a plan that stopped at an infeasible waypoint, with the path file and that
// waypoint's line in front ("p.txt:12: waypoint 9: the tether would need more than 8
// contacts"); none when the whole path was planned.
std::optional<std::string> failure_message(const ContactPlanAttempt& attempt,
                                           const std::string& source,
                                           const std::vector<int>& lines);

// The reports' `failure`: null when the whole path was planned, else `waypoint` (index),
// `line` (in the path file) and `message` (failure_message).
nlohmann::json failure_json(const ContactPlanAttempt& attempt, const std::string& source,
                            const std::vector<int>& lines);

}  // namespace tava
