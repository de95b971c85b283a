#include "tava/session/plan_report.hpp"

#include "tava/core/angles.hpp"

namespace tava {

nlohmann::json json_of(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

namespace {

nlohmann::json choice_json(const ViewpointChoice& choice) {
  return {{"position", json_of(choice.candidate.position)},
          {"reward", choice.reward},
          {"risk", choice.risk},
          {"utility", choice.utility},
          {"viewpoint", choice.candidate.viewpoint_id},
          {"manifold", choice.candidate.manifold_rank},
          {"distance_to_task_m", choice.candidate.distance_to_task},
          {"states", choice.path.size()},
          {"path_length_m", path_length(choice.path)}};
}

}  // namespace

nlohmann::json plan_json(const LoadedMap& loaded, const PlanningSetup& setup, const TaskSpec& task,
                         const Vec3& start, const TaskViews& views, const TaskPlan& plan,
                         const SelectionConfig& selection) {
  nlohmann::json waypoints = nlohmann::json::array();
  for (std::size_t n = 0; n < plan.contacts.waypoints.size(); ++n) {
    const PlannedWaypoint& waypoint = plan.contacts.waypoints[n];
    nlohmann::json contacts = nlohmann::json::array();
    for (std::size_t c = 1; c < waypoint.stack.size(); ++c) {
      contacts.push_back({{"point", json_of(waypoint.stack[c].point)},
                          {"object", loaded.map.object(waypoint.stack[c].object).name}});
    }
    waypoints.push_back({{"index", n},
                         {"position", json_of(waypoint.position)},
                         {"contact_point", json_of(waypoint.active().point)},
                         {"contacts", contacts},
                         {"static_length", waypoint.static_length},
                         {"effective_length", waypoint.effective_length},
                         {"state_risk", plan.breakdown.states[n].state_risk},
                         {"element_risk", plan.breakdown.states[n].element_risk}});
  }
  nlohmann::json front = nlohmann::json::array();
  for (const ViewpointChoice& choice : plan.pareto_front) front.push_back(choice_json(choice));
  nlohmann::json alternatives = nlohmann::json::array();
  for (const ViewpointChoice& choice : plan.alternatives) {
    alternatives.push_back(choice_json(choice));
  }
  return {
      {"scenario", loaded.scenario.name},
      {"task",
       {{"name", task.name},
        {"affordance", task.affordance},
        {"point", json_of(task.point)},
        {"heading_deg", rad_to_deg(task.heading)}}},
      {"start", json_of(start)},
      {"reel", json_of(loaded.scenario.ugv.reel_position())},
      {"viewpoint", choice_json(plan.best)},
      {"reward", plan.best.reward},
      {"risk", plan.breakdown.risk},
      {"field_risk", plan.best.risk},
      {"utility", plan.best.utility},
      {"elements", plan.element_names},
      {"path", waypoints},
      {"max_contacts", plan.contacts.max_contact_count},
      {"contact_events", plan.contacts.events.size()},
      {"wrap_margin_m", plan.wrap_margin},
      {"candidates", views.quality.candidates.size()},
      {"alternatives", alternatives},
      {"rule", to_string(selection.rule)},
      {"risk_budget", selection.rule == ViewpointRule::kBudget
                          ? nlohmann::json(selection.risk_budget)
                          : nlohmann::json(nullptr)},
      {"pareto_front", front},
      {"search",
       {{"expanded_states", plan.expanded_states}, {"reached_voxels", plan.reached_voxels}}},
      {"timings_ms",
       {{"load", loaded.load_ms},
        {"build", loaded.build_ms},
        {"fields", setup.fields_ms()},
        {"views", views.ms},
        {"risk_field", plan.field_ms},
        {"selection", plan.selection_ms}}},
  };
}

}  // namespace tava
