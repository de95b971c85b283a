// `tava tether contacts --scenario S --path P.txt [--out F.json]`: where the tether wraps the
// scenario's obstacles as the UAV flies a path from the reel, waypoint by waypoint
// ([Xiao2018plan: contact-point planning, Algorithm 4], Algorithm 4; docs/architecture.md "Where a
// contact lies").
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>

#include "cli_common.hpp"
#include "contact_events.hpp"
#include "path_check.hpp"
#include "tava/core/error.hpp"
#include "tava/tether/contact_planner.hpp"

namespace tava::cli {
namespace {

using TetherContactsOptions = WaypointPathOptions;

int run_tether_contacts(const TetherContactsOptions& options) {
  const LoadedMap loaded = load_map(options.scenario);
  const CheckedPath path = load_checked_path(loaded, options.path);
  const Vec3 reel = loaded.scenario.ugv.reel_position();

  ContactPlannerConfig config;
  config.max_contacts = options.max_contacts;
  config.max_tether_length = loaded.scenario.uav.max_tether_length;
  const auto start = std::chrono::steady_clock::now();
  const ContactPlanAttempt attempt = try_plan_contacts(loaded.map, reel, path.waypoints, config);
  const double plan_ms = milliseconds_since(start);
  const ContactPlan& plan = attempt.plan;
  const std::optional<std::string> failure = failure_message(attempt, path.source, path.lines);

  const auto name_of = [&](ObjectId id) { return loaded.map.object(id).name; };
  nlohmann::json waypoints = nlohmann::json::array();
  std::size_t longest_at = 0;
  double longest = 0.0;
  for (std::size_t index = 0; index < plan.waypoints.size(); ++index) {
    const PlannedWaypoint& planned = plan.waypoints[index];
    nlohmann::json contacts = nlohmann::json::array();
    for (std::size_t n = 1; n < planned.stack.size(); ++n) {
      contacts.push_back({{"point", json_of(planned.stack[n].point)},
                          {"object", name_of(planned.stack[n].object)}});
    }
    const double total = planned.static_length + planned.effective_length;
    if (total > longest) {
      longest = total;
      longest_at = index;
    }
    waypoints.push_back({{"index", index},
                         {"line", path.lines[index]},
                         {"position", json_of(planned.position)},
                         {"contacts", contacts},
                         {"static_length", planned.static_length},
                         {"effective_length", planned.effective_length},
                         {"total_length", total}});
  }
  const nlohmann::json events = contact_events_json(loaded.map, path.lines, plan);
  const auto pushes = static_cast<std::size_t>(std::count_if(
      plan.events.begin(), plan.events.end(),
      [](const ContactEvent& event) { return event.kind == ContactEvent::Kind::kPush; }));
  const nlohmann::json result = {
      {"scenario", loaded.scenario.name},
      {"path_file", path.source},
      {"reel", json_of(reel)},
      {"uav_radius", loaded.scenario.uav.radius},
      {"max_tether_length", config.max_tether_length},
      {"contact_limit", config.max_contacts},
      {"contact_offset", config.contact_offset},
      {"waypoint_count", path.waypoints.size()},
      {"feasible", !attempt.failure},
      {"failure", failure_json(attempt, path.source, path.lines)},
      {"waypoints", waypoints},
      {"events", events},
      {"max_contacts", plan.max_contact_count},
      {"longest_tether", plan.waypoints.empty()
                             ? nlohmann::json(nullptr)
                             : nlohmann::json{{"waypoint", longest_at}, {"length", longest}}},
      {"timings_ms",
       {{"load_scenario", loaded.load_ms},
        {"build_map", loaded.build_ms},
        {"read_path", path.read_ms},
        {"check_path", path.check_ms},
        {"plan_contacts", plan_ms}}}};
  write_json(result, options.out);

  spdlog::info(
      "{}: {} of {} waypoints planned; contacts: {} formed, {} relaxed, at most {} at once",
      path.source, plan.waypoints.size(), path.waypoints.size(), pushes,
      plan.events.size() - pushes, plan.max_contact_count);
  for (const ContactEvent& event : plan.events) {
    spdlog::info(
        "  waypoint {} (line {}): {} a contact on '{}' at ({:.3f}, {:.3f}, {:.3f}), {} now",
        event.waypoint, path.lines[event.waypoint], to_string(event.kind), name_of(event.object),
        event.point.x(), event.point.y(), event.point.z(), event.depth);
  }
  if (!plan.waypoints.empty()) {
    spdlog::info("longest tether {:.2f} m of {:.2f} m at waypoint {}; planned in {:.2f} ms",
                 longest, config.max_tether_length, longest_at, plan_ms);
  }
  // The report is written first, so that it shows how far the plan got.
  if (failure) throw InfeasibleError(*failure);
  return 0;
}

}  // namespace

void add_tether_contacts(CLI::App& tether_command, CommandList& commands) {
  auto options = std::make_shared<TetherContactsOptions>();
  CLI::App* command = tether_command.add_subcommand(
      "contacts", "plan where the tether wraps obstacles along a waypoint path");
  add_waypoint_path_options(*command, *options);
  commands.push_back({command, [options] { return run_tether_contacts(*options); }});
}

}  // namespace tava::cli
