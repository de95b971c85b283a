#include "plan_pipeline.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>

#include "task_views.hpp"
#include "tava/core/angles.hpp"
#include "tava/core/error.hpp"

namespace tava::cli {

PlanningSetup::PlanningSetup(const LoadedMap& loaded)
    : loaded_(loaded), model_(loaded.scenario.risk) {
  const auto clock = std::chrono::steady_clock::now();
  double ms = 0.0;
  distance_ = compute_field(FieldName::kDistance, loaded, ms);
  visibility_ = compute_field(FieldName::kVisibility, loaded, ms);
  inflated_ = inflate_obstacles(loaded.map, distance_, loaded.scenario.uav.radius);
  tether_clearance_ = TetherClearance(loaded.map, loaded.scenario.uav.tether_margin,
                                      {loaded.scenario.ugv.reel_position()});
  wrap_margin_ =
      WrapMargin(loaded.map, loaded.scenario.uav.wrap_margin,
                 loaded.scenario.uav.approach_wrap_margin, {loaded.scenario.ugv.reel_position()});
  fields_ms_ = milliseconds_since(clock);
}

PlanningWorld PlanningSetup::world() const {
  const Scenario& scenario = loaded_.scenario;
  return PlanningWorld{loaded_.map,
                       inflated_,
                       distance_,
                       visibility_,
                       scenario.ugv.reel_position(),
                       scenario.uav.radius,
                       scenario.uav.max_tether_length,
                       model_.exposure_for_step(distance_.geometry.resolution),
                       &tether_clearance_,
                       &wrap_margin_,
                       scenario.uav.edge_end_margin,
                       scenario.uav.level_edge_contacts};
}

Vec3 PlanningSetup::default_start() const {
  return loaded_.scenario.ugv.reel_position() + Vec3(0.0, 0.0, loaded_.scenario.uav.hover_height);
}

TaskViews PlanningSetup::views_of(const TaskSpec& task) const {
  const auto clock = std::chrono::steady_clock::now();
  TaskViews views;
  views.model = quality_model_for(loaded_.scenario, task);
  views.quality = compute_quality_map(loaded_.map, inflated_, task.frame(), views.model);
  views.ms = milliseconds_since(clock);
  if (views.quality.candidates.empty()) {
    throw InfeasibleError(
        fmt::format("no free voxel sees task '{}' from the study's distances", task.name));
  }
  return views;
}

TaskViews PlanningSetup::manual_view(const TaskSpec& task, const Vec3& viewpoint,
                                     const std::string& option) const {
  const auto clock = std::chrono::steady_clock::now();
  const GridGeometry& geometry = loaded_.map.geometry();
  const std::optional<Index3> voxel = geometry.voxel_containing(viewpoint);
  const std::string where = fmt::format("{} ({:.2f}, {:.2f}, {:.2f})", option, viewpoint.x(),
                                        viewpoint.y(), viewpoint.z());
  if (!voxel) {
    throw InputError(loaded_.scenario.source, where + " lies outside the map");
  }
  if (inflated_.blocked[geometry.index(*voxel)] != 0) {
    throw InputError(loaded_.scenario.source,
                     fmt::format("{} lies within the UAV's radius ({} m) of an obstacle", where,
                                 loaded_.scenario.uav.radius));
  }
  TaskViews views;
  views.model = quality_model_for(loaded_.scenario, task);
  views.quality = compute_quality_map(loaded_.map, inflated_, task.frame(), views.model);
  ViewpointCandidate candidate;
  candidate.voxel = *voxel;
  candidate.position = geometry.center(*voxel);
  // The candidates carry the exact (double) reward of every voxel that has one, the reward
  // field only its float rounding: a manual view of a candidate's voxel gets the reward a
  // plan by utility gives it. Every other voxel's reward is 0, in the field as here.
  for (const ViewpointCandidate& rewarded : views.quality.candidates) {
    if (rewarded.voxel == *voxel) {
      candidate.reward = rewarded.reward;
      break;
    }
  }
  candidate.viewpoint_id = "manual";
  candidate.distance_to_task = (candidate.position - task.point).norm();
  views.quality.candidates = {candidate};
  views.ms = milliseconds_since(clock);
  return views;
}

TaskPlan PlanningSetup::plan(const Vec3& start, const TaskViews& views,
                             const TaskPlannerConfig& config) const {
  spdlog::info("planning from ({:.2f}, {:.2f}, {:.2f}) over {} viewpoint candidates", start.x(),
               start.y(), start.z(), views.quality.candidates.size());
  return plan_task(world(), model_, start, views.quality.candidates, views.quality.reward, config);
}

namespace {

nlohmann::json choice_json(const ViewpointChoice& choice) {
  return {{"position", json_of(choice.candidate.position)},
          {"reward", choice.reward},
          {"risk", choice.risk},
          {"utility", choice.utility},
          {"viewpoint", choice.candidate.viewpoint_id},
          {"manifold", choice.candidate.manifold_rank},
          {"distance_to_task_m", choice.candidate.distance_to_task},
          {"states", choice.path.size()}};
}

}  // namespace

nlohmann::json plan_json(const LoadedMap& loaded, const PlanningSetup& setup, const TaskSpec& task,
                         const Vec3& start, const TaskViews& views, const TaskPlan& plan) {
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

}  // namespace tava::cli
