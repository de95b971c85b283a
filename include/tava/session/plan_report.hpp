// The JSON of plans as every front end reports them (docs/formats.md, "tava plan").
#pragma once

#include <nlohmann/json.hpp>

#include "tava/core/types.hpp"
#include "tava/plan/task_planner.hpp"
#include "tava/session/planning_setup.hpp"

namespace tava {

// A point or vector as a JSON array [x, y, z].
nlohmann::json json_of(const Vec3& v);

// The plan's JSON (docs/formats.md, "tava plan"): viewpoint, path with contacts, risk,
// reward, utility, breakdown, alternatives, search statistics and timings.
nlohmann::json plan_json(const LoadedMap& loaded, const PlanningSetup& setup, const TaskSpec& task,
                         const Vec3& start, const TaskViews& views, const TaskPlan& plan,
                         const SelectionConfig& selection);

}  // namespace tava
