// From a task's quality map to a flyable plan: the min-risk field from the UAV's position,
// the viewpoint of best utility, its path with the tether contacts, and the risk breakdown.
// Every plan it returns passed validate_plan; when none can, it says why (InfeasibleError).
#pragma once

#include <string>
#include <vector>

#include "tava/map/inflation.hpp"
#include "tava/map/scalar_field.hpp"
#include "tava/map/tether_margin.hpp"
#include "tava/plan/risk_search.hpp"
#include "tava/plan/viewpoint_selection.hpp"
#include "tava/risk/risk_evaluator.hpp"
#include "tava/tether/contact_planner.hpp"
#include "tava/tether/wrap_margin.hpp"

namespace tava {

// The map and its fields, computed once per scenario.
struct PlanningWorld {
  const VoxelMap& map;            // the original map: the tether wraps and releases on it
  const InflatedMask& free;       // the map inflated by the UAV's radius (where it may fly)
  const ScalarField& distance;    // distance field (clearance)
  const ScalarField& visibility;  // visibility field (mean isovist length)
  Vec3 reel = Vec3::Zero();
  double uav_radius = 0.3;
  double max_tether_length = 10.0;
  // RiskState::exposure of every state: the grid's resolution over the risk model's
  // calibration step (RiskModel::exposure_for_step); plan_task refuses a mismatch.
  double state_exposure = 1.0;
  // The clearance planned tethers keep from objects that forbid contact (uav.tether_margin);
  // nullptr: none. It only rejects tethers, never changes where they wrap.
  const TetherClearance* tether_clearance = nullptr;
  // The margin planned free tethers keep from wrapping edges they pass (uav.wrap_margin);
  // nullptr: none. Like the clearance, it only rejects.
  const WrapMargin* wrap_margin = nullptr;
  // Planned contacts keep this far from corners and edge ends (uav.edge_end_margin), metres.
  double edge_end_margin = 0.0;
  // Whether planned contacts may lie on level edges (uav.level_edge_contacts).
  bool level_edge_contacts = true;
};

struct TaskPlannerConfig {
  RiskSearchConfig search;    // the min-risk search (tether rule, max risk)
  SelectionConfig selection;  // utility, alternatives
};

struct TaskPlan {
  ViewpointChoice best;                       // the chosen viewpoint and its min-risk path
  std::vector<ViewpointChoice> alternatives;  // runners-up, best first
  // The candidates' reward-risk Pareto front, by increasing risk (SelectionConfig::pareto_front;
  // empty otherwise).
  std::vector<ViewpointChoice> pareto_front;
  ContactPlan contacts;                    // the path's waypoints with their contact stacks
  PathRisk breakdown;                      // per state, per element
  std::vector<std::string> element_names;  // the breakdown's columns
  // Of the search, which stops once no candidate it has not settled can enter the ranking
  // (reward at the destination): the choices are the full field's, the counts smaller.
  std::size_t expanded_states = 0;
  std::size_t reached_voxels = 0;
  // The wrap margin the plan keeps: the world's, or its approach margin where no plan could
  // keep that (plan_task's second try), metres.
  double wrap_margin = 0.0;
  double field_ms = 0.0;  // the min-risk field (both tries, when there were two)
  double selection_ms = 0.0;
};

// `contacts` with the world's tether rules applied on top: its clearance and wrap margin where
// `contacts` has none, the larger edge-end margin, level edges only where both allow them, and
// the reel's tether length at most. What plan_task and the baseline planners plan with.
ContactPlannerConfig contact_rules_within(const PlanningWorld& world,
                                          ContactPlannerConfig contacts);

// Plans from `start` to the best reachable candidate, keeping the world's wrap margin or, where
// no plan can, its approach margin (a second search). Throws InfeasibleError with the reason
// when the start is not free, no candidate is reachable, or no plan passes validate_plan.
TaskPlan plan_task(const PlanningWorld& world, const RiskModel& model, const Vec3& start,
                   const std::vector<ViewpointCandidate>& candidates, const ScalarField& reward,
                   const TaskPlannerConfig& config = {});

// The risk states of a planned path, for the evaluator: clearance and visibility from the
// fields, the tether from each waypoint's contact stack.
std::vector<RiskState> risk_states_of(const PlanningWorld& world, const ContactPlan& plan);

// The safety rules of a plan: every waypoint inside the map and free for the UAV's radius,
// every segment clear of the inflated obstacles, the tether within its length, each of its
// segments clear of the map's obstacles and of the tether clearance, and in contact only with
// objects that allow it; the free tether keeps the wrap margin its rule applies. Throws
// InfeasibleError naming the first breach.
void validate_plan(const PlanningWorld& world, const ContactPlan& plan);

}  // namespace tava
