#include "contact_events.hpp"

#include "cli_common.hpp"

namespace tava::cli {

const char* to_string(ContactEvent::Kind kind) {
  return kind == ContactEvent::Kind::kPush ? "push" : "pop";
}

nlohmann::json contact_events_json(const VoxelMap& map, const std::vector<int>& lines,
                                   const ContactPlan& plan) {
  nlohmann::json events = nlohmann::json::array();
  for (const ContactEvent& event : plan.events) {
    events.push_back({{"kind", to_string(event.kind)},
                      {"waypoint", event.waypoint},
                      {"line", lines[event.waypoint]},
                      {"point", json_of(event.point)},
                      {"object", map.object(event.object).name},
                      {"depth", event.depth}});
  }
  return events;
}

}  // namespace tava::cli
