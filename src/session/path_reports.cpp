#include "tava/session/path_reports.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "tava/core/stopwatch.hpp"
#include "tava/io/path_file.hpp"
#include "tava/plan/task_planner.hpp"
#include "tava/risk/risk_evaluator.hpp"
#include "tava/session/contact_events.hpp"
#include "tava/session/json_of.hpp"
#include "tava/session/planning_setup.hpp"
#include "tava/tether/contact_planner.hpp"

namespace tava {
namespace {

nlohmann::json states_json(const std::vector<std::string>& names, const PathFile& path,
                           const std::vector<RiskState>& states, const PathRisk& risk) {
  nlohmann::json result = nlohmann::json::array();
  for (std::size_t index = 0; index < states.size(); ++index) {
    const RiskState& state = states[index];
    const StateRisk& state_risk = risk.states[index];
    nlohmann::json elements = nlohmann::json::object();
    for (std::size_t k = 0; k < names.size(); ++k) {
      elements[names[k]] = state_risk.element_risk[k];
    }
    // +inf (no obstacle or wall in range) is written as null.
    result.push_back({{"index", index},
                      {"line", path.lines[index]},
                      {"position", json_of(state.position)},
                      {"clearance", state.clearance},
                      {"visibility", state.visibility},
                      {"tether_length", state.tether_length},
                      {"contact_count", state.contact_count},
                      {"anchor_elevation", state.anchor_elevation},
                      {"exposure", state.exposure},
                      {"element_risk", elements},
                      {"state_risk", state_risk.state_risk}});
  }
  return result;
}

nlohmann::json contacts_json(const LoadedMap& loaded, const PathFile& path,
                             const ContactPlan& plan) {
  return {{"max_contacts", plan.max_contact_count},
          {"events", contact_events_json(loaded.map, path.lines, plan)}};
}

}  // namespace

PathReport tether_contacts_of(const LoadedMap& loaded, const CheckedPath& path, int max_contacts) {
  const Vec3 reel = loaded.scenario.ugv.reel_position();

  ContactPlannerConfig config;
  config.max_contacts = max_contacts;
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
  PathReport out;
  out.failure = failure;
  out.report = {{"scenario", loaded.scenario.name},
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
                {"longest_tether", plan.waypoints.empty() ? nlohmann::json(nullptr)
                                                          : nlohmann::json{{"waypoint", longest_at},
                                                                           {"length", longest}}},
                {"timings_ms",
                 {{"load_scenario", loaded.load_ms},
                  {"build_map", loaded.build_ms},
                  {"read_path", path.read_ms},
                  {"check_path", path.check_ms},
                  {"plan_contacts", plan_ms}}}};
  out.summary.push_back(fmt::format(
      "{}: {} of {} waypoints planned; contacts: {} formed, {} relaxed, at most {} at once",
      path.source, plan.waypoints.size(), path.waypoints.size(), pushes,
      plan.events.size() - pushes, plan.max_contact_count));
  for (const ContactEvent& event : plan.events) {
    out.summary.push_back(fmt::format(
        "  waypoint {} (line {}): {} a contact on '{}' at ({:.3f}, {:.3f}, {:.3f}), {} now",
        event.waypoint, path.lines[event.waypoint], to_string(event.kind), name_of(event.object),
        event.point.x(), event.point.y(), event.point.z(), event.depth));
  }
  if (!plan.waypoints.empty()) {
    out.summary.push_back(
        fmt::format("longest tether {:.2f} m of {:.2f} m at waypoint {}; planned in {:.2f} ms",
                    longest, config.max_tether_length, longest_at, plan_ms));
  }
  return out;
}

PathReport risk_of_path(const LoadedMap& loaded, const std::string& path_file, int max_contacts) {
  const auto clock = std::chrono::steady_clock::now();
  // The file first: a malformed path fails before the fields are computed.
  auto step = std::chrono::steady_clock::now();
  const PathFile path = read_path(path_file);
  const double read_ms = milliseconds_since(step);
  const PlanningSetup setup(loaded);
  step = std::chrono::steady_clock::now();
  check_path(loaded, setup.inflated(), path, path_file);
  const double check_ms = milliseconds_since(step);

  step = std::chrono::steady_clock::now();
  ContactPlannerConfig config;
  config.max_contacts = max_contacts;
  config.max_tether_length = loaded.scenario.uav.max_tether_length;
  const ContactPlanAttempt attempt =
      try_plan_contacts(loaded.map, loaded.scenario.ugv.reel_position(), path.waypoints, config);
  const ContactPlan& plan = attempt.plan;
  const double contacts_ms = milliseconds_since(step);

  step = std::chrono::steady_clock::now();
  const PlanningWorld world = setup.world();
  const std::vector<RiskState> states = risk_states_of(world, plan);
  const RiskModel& model = setup.risk_model();
  const PathRisk risk = evaluate_path_risk(model, states);
  const double risk_ms = milliseconds_since(step);
  const std::vector<std::string> names = model.element_names();

  // An infeasible path has no risk; its states up to the failure are still reported.
  const bool feasible = !attempt.failure;
  PathReport out;
  out.failure = failure_message(attempt, path_file, path.lines);
  out.report = {{"scenario", loaded.scenario.name},
                {"path_file", path_file},
                {"feasible", feasible},
                {"failure", failure_json(attempt, path_file, path.lines)},
                {"risk", feasible ? nlohmann::json(risk.risk) : nullptr},
                {"log_survival", feasible ? nlohmann::json(risk.log_survival) : nullptr},
                {"element_names", names},
                {"states", states_json(names, path, states, risk)},
                {"contacts", contacts_json(loaded, path, plan)},
                {"timings_ms",
                 {{"load", loaded.load_ms},
                  {"build", loaded.build_ms},
                  {"read_path", read_ms},
                  {"fields", setup.fields_ms()},
                  {"check_path", check_ms},
                  {"plan_contacts", contacts_ms},
                  {"risk", risk_ms},
                  {"total", milliseconds_since(clock)}}}};
  if (out.failure) return out;
  std::size_t riskiest = 0;
  for (std::size_t n = 1; n < risk.states.size(); ++n) {
    if (risk.states[n].state_risk > risk.states[riskiest].state_risk) riskiest = n;
  }
  out.summary.push_back(fmt::format(
      "{}: risk {:.4f} over {} states; riskiest state {} (line {}) at {:.4f}; {} contacts at "
      "most",
      path_file, risk.risk, states.size(), riskiest, path.lines[riskiest],
      risk.states[riskiest].state_risk, plan.max_contact_count));
  return out;
}

}  // namespace tava
