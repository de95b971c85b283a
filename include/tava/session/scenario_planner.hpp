// The risk-aware planner behind a mission, as every front end builds it: the scenario's fields,
// computed once (PlanningSetup), and each task's valued views, computed on first use. It keeps
// each plan's JSON for the report.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tava/assist/mission.hpp"
#include "tava/session/planning_setup.hpp"

namespace tava {

class ScenarioPlanner final : public MissionPlanner {
 public:
  // `manual`: a viewpoint per task, flown to instead of the best by utility. Checked here,
  // before anything flies: InputError when a task is not the scenario's, or its viewpoint lies
  // outside the map or within the UAV's radius of an obstacle. `selection`: how the other
  // tasks' viewpoints are chosen (rule, budget, Pareto front, runners-up). `setup` must outlive
  // this.
  explicit ScenarioPlanner(const PlanningSetup& setup,
                           const std::map<std::string, Vec3>& manual = {},
                           const SelectionConfig& selection = {});

  // plan_task from `from` over the task's views; InfeasibleError when there is no safe route.
  // `stop` ends the search at its next settled voxel (InfeasibleError "planning stopped"). One
  // plan at a time (it caches views and keeps the plans' JSON).
  MissionRoute plan_to(const std::string& task_name, const Vec3& from,
                       const std::atomic<bool>& stop) override;
  // To runner-up k: the plan ranks the task's views as plan_to does, then plans to the k-th
  // runner-up's voxel as to a manual viewpoint. To a manual viewpoint: that voxel as the only
  // candidate. InfeasibleError when there is no such runner-up, the point cannot be flown to, or
  // no safe route reaches it.
  MissionRoute plan_view(const std::string& task_name, const ViewChoice& choice, const Vec3& from,
                         const std::atomic<bool>& stop) override;

  // Every plan made so far (docs/formats.md, "tava plan"), in order.
  const nlohmann::json& plans() const { return plans_; }

 private:
  const TaskViews& views_of(const TaskSpec& task);
  // The plan over `views` (kept for the report), as a route.
  MissionRoute route_over(const TaskSpec& task, const TaskViews& views, const Vec3& from,
                          const std::atomic<bool>& stop, TaskPlan* plan_out = nullptr);

  const PlanningSetup& setup_;
  SelectionConfig selection_;
  std::map<std::string, TaskViews> views_;
  nlohmann::json plans_ = nlohmann::json::array();
};

}  // namespace tava
