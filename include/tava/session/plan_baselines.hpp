// `tava plan --baselines`: the conventional planners the risk-aware one is compared with
// ([Xiao2020risk: the planner, Algorithm 2], Fig 4.7: "additive state risk can pick the riskier
// path"), each run to the viewpoint the formal planner chose and valued by the same formula as the
// formal plan.
//
// - shortest: the plain 26-connected Dijkstra with no state cost, one per metre flown;
// - additive state risk: the plain Dijkstra whose step cost is the state risk of the voxel
//   entered, 1 − Π_k (1 − r_k) over the locale elements there and the traverse elements of a
//   straight tether from the reel (its length, no contacts, the elevation above the reel), with
//   no cost per metre. A voxel Dijkstra has one state per voxel, so the action elements (action
//   length, turn), which read the last two moves, cannot be in it, and neither can a tether
//   that wraps: both are what the formal planner adds.
//
// Each path, as voxel centres, is then given the formal planner's treatment: its tether
// contacts (plan_contacts), the plan's safety rules (validate_plan) and Eq 3.7 on its states
// (risk_states_of, evaluate_path_risk). A path the tether rule or the safety rules reject is
// infeasible, with the reason, and has no risk.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tava/plan/task_planner.hpp"
#include "tava/session/planning_setup.hpp"

namespace tava {

struct BaselineConfig {
  double shortest_length_weight = 1.0;  // cost per metre of the shortest-path baseline
  double additive_length_weight = 0.0;  // cost per metre of the additive baseline (state risk only)
};

// A path valued by the formal risk.
struct BaselinePath {
  std::vector<Index3> voxels;  // start first; empty when the viewpoint is unreachable
  double length_m = 0.0;       // along the voxel centres
  bool feasible = false;       // the tether rule and validate_plan accept it
  std::string reason;          // why not, when infeasible
  std::optional<double> risk;  // Eq 3.7 on the path; only when feasible
  std::size_t max_contacts = 0;
  double ms = 0.0;  // search and evaluation
};

struct PlanBaselines {
  BaselinePath shortest;
  BaselinePath additive_state_risk;
};

// The state cost of the additive baseline, one per voxel of the planning grid (see above).
std::vector<double> additive_state_costs(const PlanningWorld& world, const RiskModel& model);

// Plans contacts along `voxels`' centres with `contacts`, checks the plan with validate_plan and
// evaluates its risk; infeasible (with the reason) when either rejects it.
BaselinePath evaluate_formally(const PlanningWorld& world, const RiskModel& model,
                               const ContactPlannerConfig& contacts,
                               const std::vector<Index3>& voxels);

// Both baselines from the formal plan's start to its chosen viewpoint. `search` is the formal
// planner's (the tether rule: contacts, tether length).
PlanBaselines plan_baselines(const PlanningSetup& setup, const TaskPlan& plan,
                             const RiskSearchConfig& search, const BaselineConfig& config = {});

// docs/formats.md "tava plan", key `baselines`: `formal` (the plan itself, for comparison),
// `shortest`, `additive_state_risk`.
nlohmann::json baselines_json(const TaskPlan& plan, const PlanBaselines& baselines);

}  // namespace tava
