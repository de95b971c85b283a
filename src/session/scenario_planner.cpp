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
  return route_over(task, views_of(task), from, stop);
}

MissionRoute ScenarioPlanner::plan_view(const std::string& task_name, const ViewChoice& choice,
                                        const Vec3& from, const std::atomic<bool>& stop) {
  if (choice.kind == ViewChoice::Kind::kBest) return plan_to(task_name, from, stop);
  const TaskSpec& task = find_task_or_fail(setup_.loaded().scenario, task_name);
  Vec3 viewpoint = choice.viewpoint;
  std::string what = "the chosen viewpoint";
  if (choice.kind == ViewChoice::Kind::kRunnerUp) {
    TaskPlan ranked;
    route_over(task, views_of(task), from, stop, &ranked);
    if (choice.runner_up == 0 || choice.runner_up > ranked.alternatives.size()) {
      throw InfeasibleError(fmt::format("no runner-up {}: the plan ranked {}", choice.runner_up,
                                        ranked.alternatives.size()));
    }
    viewpoint = ranked.alternatives[choice.runner_up - 1].candidate.position;
    what = fmt::format("runner-up {}", choice.runner_up);
  }
  TaskViews manual;
  try {
    manual = setup_.manual_view(task, viewpoint, what);
  } catch (const InputError& error) {
    throw InfeasibleError(error.message());
  }
  return route_over(task, manual, from, stop);
}

MissionRoute ScenarioPlanner::route_over(const TaskSpec& task, const TaskViews& views,
                                         const Vec3& from, const std::atomic<bool>& stop,
                                         TaskPlan* plan_out) {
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
  const auto candidate_of = [](const ViewpointChoice& choice) {
    return RouteCandidate{choice.candidate.position, choice.reward, choice.risk, choice.utility,
                          path_length(choice.path)};
  };
  route.ranked.push_back(candidate_of(plan.best));
  for (const ViewpointChoice& choice : plan.alternatives)
    route.ranked.push_back(candidate_of(choice));
  for (const ViewpointChoice& choice : plan.pareto_front) {
    route.pareto_front.push_back(candidate_of(choice));
  }
  if (plan_out != nullptr) *plan_out = std::move(plan);
  return route;
}

const TaskViews& ScenarioPlanner::views_of(const TaskSpec& task) {
  auto found = views_.find(task.name);
  if (found == views_.end()) found = views_.emplace(task.name, setup_.views_of(task)).first;
  return found->second;
}

}  // namespace tava
