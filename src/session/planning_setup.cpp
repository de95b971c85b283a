#include "tava/session/planning_setup.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>

#include "tava/core/error.hpp"
#include "tava/core/stopwatch.hpp"
#include "tava/session/task_views.hpp"

namespace tava {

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

std::string PlanningSetup::viewpoint_problem(const Vec3& viewpoint) const {
  const GridGeometry& geometry = loaded_.map.geometry();
  const std::optional<Index3> voxel = geometry.voxel_containing(viewpoint);
  if (!voxel) return "lies outside the map";
  if (inflated_.blocked[geometry.index(*voxel)] != 0) {
    return fmt::format("lies within the UAV's radius ({} m) of an obstacle",
                       loaded_.scenario.uav.radius);
  }
  return "";
}

TaskViews PlanningSetup::manual_view(const TaskSpec& task, const Vec3& viewpoint,
                                     const std::string& option) const {
  const auto clock = std::chrono::steady_clock::now();
  const std::string problem = viewpoint_problem(viewpoint);
  if (!problem.empty()) {
    throw InputError(loaded_.scenario.source,
                     fmt::format("{} ({:.2f}, {:.2f}, {:.2f}) {}", option, viewpoint.x(),
                                 viewpoint.y(), viewpoint.z(), problem));
  }
  const GridGeometry& geometry = loaded_.map.geometry();
  const std::optional<Index3> voxel = geometry.voxel_containing(viewpoint);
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

}  // namespace tava
