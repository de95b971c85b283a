// What the commands that serve a task share: finding the task and valuing views of it.
#pragma once

#include <string>

#include "tava/scenario/scenario.hpp"
#include "tava/viewpoint/quality_map.hpp"

namespace tava {

// The scenario's task of this name; InputError listing the tasks when there is none.
const TaskSpec& find_task_or_fail(const Scenario& scenario, const std::string& name);

// The viewpoint study's manifolds for the task's affordance, as a quality model. InputError
// when the scenario names no study or the study has no trials for the affordance.
QualityModel quality_model_for(const Scenario& scenario, const TaskSpec& task);

}  // namespace tava
