// The planner as every front end builds it from a scenario: its fields, inflated map, tether
// clearance and wrap margin, computed once; a task's valued views; the plan for a task from a
// start.
#pragma once

#include <string>

#include "tava/map/inflation.hpp"
#include "tava/map/tether_margin.hpp"
#include "tava/plan/task_planner.hpp"
#include "tava/risk/risk_model.hpp"
#include "tava/session/loaded_map.hpp"
#include "tava/tether/wrap_margin.hpp"
#include "tava/viewpoint/quality_map.hpp"

namespace tava {

// A task's valued views.
struct TaskViews {
  QualityModel model;
  QualityMap quality;
  double ms = 0.0;
};

class PlanningSetup {
 public:
  // Computes the distance and visibility fields and the inflated map (logged, timed). `loaded`
  // must outlive the setup.
  explicit PlanningSetup(const LoadedMap& loaded);
  PlanningSetup(const PlanningSetup&) = delete;  // its wrap margin refers to its own fields
  PlanningSetup& operator=(const PlanningSetup&) = delete;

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
  // Why `viewpoint` cannot be flown to ("lies outside the map", "lies within the UAV's radius
  // (0.5 m) of an obstacle"); empty when it can.
  std::string viewpoint_problem(const Vec3& viewpoint) const;
  // plan_task with the scenario's world and risk model.
  TaskPlan plan(const Vec3& start, const TaskViews& views, const TaskPlannerConfig& config) const;

  const LoadedMap& loaded() const { return loaded_; }
  const ScalarField& distance() const { return distance_; }
  const ScalarField& visibility() const { return visibility_; }
  const InflatedMask& inflated() const { return inflated_; }
  const TetherClearance& tether_clearance() const { return tether_clearance_; }
  const WrapMargin& wrap_margin() const { return wrap_margin_; }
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

}  // namespace tava
