// The JSON of plans as every front end reports them (docs/formats.md, "tava plan").
#pragma once

#include <nlohmann/json.hpp>

#include "tava/plan/task_planner.hpp"
#include "tava/session/json_of.hpp"
#include "tava/session/planning_setup.hpp"

namespace tava {

// The plan's JSON (docs/formats.md, "tava plan"): viewpoint, path with contacts, risk,
// reward, utility, breakdown, alternatives, search statistics and timings.
nlohmann::json plan_json(const LoadedMap& loaded, const PlanningSetup& setup, const TaskSpec& task,
                         const Vec3& start, const TaskViews& views, const TaskPlan& plan,
                         const SelectionConfig& selection);

}  // namespace tava
