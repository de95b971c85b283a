#include "tava/session/task_views.hpp"

#include "tava/core/error.hpp"
#include "tava/viewpoint/study.hpp"

namespace tava {

const TaskSpec& find_task_or_fail(const Scenario& scenario, const std::string& name) {
  if (const TaskSpec* task = scenario.find_task(name)) return *task;
  std::string names;
  for (const TaskSpec& task : scenario.tasks) names += (names.empty() ? "" : ", ") + task.name;
  throw InputError(scenario.source, "no task '" + name + "'; the scenario's tasks are: " +
                                        (names.empty() ? "(none)" : names));
}

QualityModel quality_model_for(const Scenario& scenario, const TaskSpec& task) {
  if (!scenario.viewpoint_study) {
    throw InputError(scenario.source,
                     "key 'viewpoint_study' is needed to value viewpoints (docs/formats.md)");
  }
  const ViewpointTable viewpoints = read_viewpoints(scenario.viewpoint_study->viewpoints);
  const TrialTable trials = read_trials(scenario.viewpoint_study->trials, viewpoints);
  // The paper's cuts: 1.15, and 1.14 for traversability (as data/viewpoint-study/README.md).
  StudyConfig config;
  config.cutoff_by_affordance["traversability"] = 1.14;
  const StudyResult study = analyze_study(trials, viewpoints, config);
  for (const AffordanceManifolds& result : study.affordances) {
    if (result.affordance == task.affordance) return make_quality_model(viewpoints, result);
  }
  throw InputError(scenario.viewpoint_study->trials,
                   "the study has no trials for affordance '" + task.affordance + "' (task '" +
                       task.name + "', " + scenario.source + ":" + std::to_string(task.line) + ")");
}

}  // namespace tava
