// The contact events of a planned path as JSON: what `tava tether contacts` and `tava risk eval`
// both report (docs/formats.md).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "tava/map/voxel_map.hpp"
#include "tava/tether/contact_planner.hpp"

namespace tava::cli {

// "push" or "pop".
const char* to_string(ContactEvent::Kind kind);

// Each event: kind, waypoint, line (of the waypoint in its file: `lines[waypoint]`), point,
// object (by name), depth.
nlohmann::json contact_events_json(const VoxelMap& map, const std::vector<int>& lines,
                                   const ContactPlan& plan);

}  // namespace tava::cli
