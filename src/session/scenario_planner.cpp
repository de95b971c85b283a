#include "tava/session/scenario_planner.hpp"

#include <fmt/format.h>

#include "tava/core/error.hpp"
#include "tava/session/plan_report.hpp"
#include "tava/session/task_views.hpp"

namespace tava {

ScenarioPlanner::ScenarioPlanner(const PlanningSetup& setup,
                                 const std::map<std::string, Vec3>& manual,
                                 const SelectionConfig& selection)
    : setup_(setup), selection_(selection) {
  for (const auto& [name, viewpoint] : manual) {
    const TaskSpec& task = find_task_or_fail(setup.loaded().scenario, name);
    views_.emplace(name,
                   setup.manual_view(task, viewpoint, fmt::format("the viewpoint for '{}'", name)));
  }
}

MissionRoute ScenarioPlanner::plan_to(const std::string& task_name, const Vec3& from,
                                      const std::atomic<bool>& stop) {
  const TaskSpec& task = find_task_or_fail(setup_.loaded().scenario, task_name);
  const TaskViews& views = views_of(task);
  TaskPlannerConfig config;
  config.selection = selection_;
  config.search.stop = &stop;
  const auto stopped = [] { return InfeasibleError("planning stopped before it finished"); };
  TaskPlan plan;
  try {
    plan = setup_.plan(from, views, config);
  } catch (const InfeasibleError&) {
    if (stop.load()) throw stopped();  // what a cut-short search found is not the answer
    throw;
  }
  if (stop.load()) throw stopped();
  plans_.push_back(plan_json(setup_.loaded(), setup_, task, from, views, plan, selection_));
  MissionRoute route;
  route.waypoints = plan.contacts.waypoints;
  route.viewpoint = plan.best.candidate.position;
  route.task_point = task.point;
  route.risk = plan.breakdown.risk;
  route.reward = plan.best.reward;
  route.utility = plan.best.utility;
  return route;
}

const TaskViews& ScenarioPlanner::views_of(const TaskSpec& task) {
  auto found = views_.find(task.name);
  if (found == views_.end()) found = views_.emplace(task.name, setup_.views_of(task)).first;
  return found->second;
}

}  // namespace tava
