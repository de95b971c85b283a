// What `tava plan` and `tava assist` share: a scenario's fields, computed once, and the plan
// for a task from a start, as JSON.
#pragma once

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "tava/map/inflation.hpp"
#include "tava/map/tether_margin.hpp"
#include "tava/plan/task_planner.hpp"
#include "tava/risk/risk_model.hpp"
#include "tava/tether/wrap_margin.hpp"
#include "tava/viewpoint/quality_map.hpp"

namespace tava::cli {

// A task's valued views.
struct TaskViews {
  QualityModel model;
  QualityMap quality;
  double ms = 0.0;
};

class PlanningSetup {
 public:
  // Computes the distance and visibility fields and the inflated map (logged, timed).
  explicit PlanningSetup(const LoadedMap& loaded);

  PlanningWorld world() const;
  const RiskModel& risk_model() const { return model_; }
  // The hover point above the reel where a flight starts after take-off.
  Vec3 default_start() const;
  TaskViews views_of(const TaskSpec& task) const;
  // A manually specified viewpoint as the only candidate, rewarded as the quality map rewards
  // its voxel (0 where the study gives none). InputError (exit 3) when it lies outside the map
  // or within the UAV's radius of an obstacle; `option` names the flag in the message.
  TaskViews manual_view(const TaskSpec& task, const Vec3& viewpoint,
                        const std::string& option) const;
  // plan_task with the scenario's world and risk model.
  TaskPlan plan(const Vec3& start, const TaskViews& views, const TaskPlannerConfig& config) const;

  const LoadedMap& loaded() const { return loaded_; }
  const ScalarField& distance() const { return distance_; }
  const ScalarField& visibility() const { return visibility_; }
  const InflatedMask& inflated() const { return inflated_; }
  double fields_ms() const { return fields_ms_; }

 private:
  const LoadedMap& loaded_;
  ScalarField distance_;
  ScalarField visibility_;
  TetherClearance tether_clearance_;  // uav.tether_margin around objects that forbid contact
  WrapMargin wrap_margin_;  // uav.wrap_margin, approach_wrap_margin: from edges a plan runs past
  InflatedMask inflated_;
  RiskModel model_;
  double fields_ms_ = 0.0;
};

// The plan's JSON (docs/formats.md, "tava plan"): viewpoint, path with contacts, risk,
// reward, utility, breakdown, alternatives, search statistics and timings.
nlohmann::json plan_json(const LoadedMap& loaded, const PlanningSetup& setup, const TaskSpec& task,
                         const Vec3& start, const TaskViews& views, const TaskPlan& plan);

}  // namespace tava::cli
