#include "tava/session/contact_events.hpp"

#include <fmt/format.h>

#include "tava/session/json_of.hpp"

namespace tava {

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

std::optional<std::string> failure_message(const ContactPlanAttempt& attempt,
                                           const std::string& source,
                                           const std::vector<int>& lines) {
  if (!attempt.failure) return std::nullopt;
  return fmt::format("{}:{}: {}", source, lines[attempt.failure->waypoint],
                     attempt.failure->message);
}

nlohmann::json failure_json(const ContactPlanAttempt& attempt, const std::string& source,
                            const std::vector<int>& lines) {
  if (!attempt.failure) return nullptr;
  return {{"waypoint", attempt.failure->waypoint},
          {"line", lines[attempt.failure->waypoint]},
          {"message", *failure_message(attempt, source, lines)}};
}

}  // namespace tava
