#include "tava/session/plan_baselines.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "tava/core/error.hpp"
#include "tava/core/stopwatch.hpp"
#include "tava/core/tether_coordinates.hpp"
#include "tava/plan/plain_search.hpp"
#include "tava/plan/risk_costs.hpp"

namespace tava {
namespace {

double polyline_length(const std::vector<Vec3>& points) {
  double length = 0.0;
  for (std::size_t n = 1; n < points.size(); ++n) length += (points[n] - points[n - 1]).norm();
  return length;
}

std::vector<Vec3> centres_of(const GridGeometry& geometry, const std::vector<Index3>& voxels) {
  std::vector<Vec3> centres;
  centres.reserve(voxels.size());
  for (const Index3& voxel : voxels) centres.push_back(geometry.center(voxel));
  return centres;
}

BaselinePath baseline_to(const PlanningWorld& world, const RiskModel& model,
                         const ContactPlannerConfig& contacts, const Vec3& start,
                         const Index3& goal, const std::vector<double>& state_cost,
                         double length_weight) {
  const auto clock = std::chrono::steady_clock::now();
  const PlainField field = plain_dijkstra(world.free, start, state_cost, length_weight);
  BaselinePath path = evaluate_formally(world, model, contacts, field.path_to(goal));
  path.ms = milliseconds_since(clock);
  return path;
}

nlohmann::json path_json(const BaselinePath& path, const char* cost) {
  return {{"cost", cost},
          {"feasible", path.feasible},
          {"reason", path.reason},
          {"risk", path.risk ? nlohmann::json(*path.risk) : nlohmann::json(nullptr)},
          {"length_m", path.length_m},
          {"waypoints", path.voxels.size()},
          {"max_contacts", path.max_contacts},
          {"ms", path.ms}};
}

}  // namespace

std::vector<double> additive_state_costs(const PlanningWorld& world, const RiskModel& model) {
  // The planner's own step costs, so the baseline's state risk carries the same calibration
  // (exposure per state of this grid) as the formal search.
  const RiskStepCosts costs(model, world.distance, world.visibility, world.uav_radius);
  const GridGeometry& geometry = world.free.geometry;
  std::vector<double> state_cost(geometry.voxel_count(), 0.0);
  for (std::size_t voxel = 0; voxel < state_cost.size(); ++voxel) {
    if (world.free.blocked[voxel] != 0) continue;  // never entered
    const TetherCoordinates straight =
        to_tether(geometry.center(geometry.voxel_of_index(voxel)) - world.reel);
    TetherState tether;
    tether.length = straight.length;
    tether.anchor_elevation = straight.elevation;
    // −log(1 − r) summed over the elements is −log of the state's survival.
    state_cost[voxel] = -std::expm1(-(costs.locale_cost(voxel) + costs.traverse_cost(tether)));
  }
  return state_cost;
}

BaselinePath evaluate_formally(const PlanningWorld& world, const RiskModel& model,
                               const ContactPlannerConfig& contacts,
                               const std::vector<Index3>& voxels) {
  BaselinePath path;
  path.voxels = voxels;
  if (voxels.empty()) {
    path.reason = "the viewpoint is unreachable";
    return path;
  }
  const std::vector<Vec3> centres = centres_of(world.free.geometry, voxels);
  path.length_m = polyline_length(centres);
  try {
    const ContactPlan plan = plan_contacts(world.map, world.reel, centres, contacts);
    validate_plan(world, plan);
    path.max_contacts = plan.max_contact_count;
    path.risk = evaluate_path_risk(model, risk_states_of(world, plan)).risk;
    path.feasible = true;
  } catch (const InfeasibleError& error) {
    path.reason = error.what();
  } catch (const std::invalid_argument& error) {  // e.g. the reel does not see the start
    path.reason = error.what();
  }
  return path;
}

PlanBaselines plan_baselines(const PlanningSetup& setup, const TaskPlan& plan,
                             const RiskSearchConfig& search, const BaselineConfig& config) {
  if (plan.best.path.empty()) throw std::invalid_argument("plan_baselines: the plan has no path");
  const PlanningWorld world = setup.world();
  const RiskModel& model = setup.risk_model();
  const ContactPlannerConfig contacts = contact_rules_within(world, search.contacts);
  const Vec3 start = plan.best.path.front().position;
  const Index3 goal = plan.best.path.back().voxel;
  PlanBaselines baselines;
  baselines.shortest = baseline_to(world, model, contacts, start, goal,
                                   std::vector<double>(world.free.geometry.voxel_count(), 0.0),
                                   config.shortest_length_weight);
  baselines.additive_state_risk =
      baseline_to(world, model, contacts, start, goal, additive_state_costs(world, model),
                  config.additive_length_weight);
  const auto describe = [](const char* name, const BaselinePath& path) {
    if (path.feasible) {
      spdlog::info("baseline {}: risk {:.3f}, {:.2f} m, {} waypoints, {} contacts at most", name,
                   *path.risk, path.length_m, path.voxels.size(), path.max_contacts);
    } else {
      spdlog::info("baseline {}: infeasible: {}", name, path.reason);
    }
  };
  describe("shortest", baselines.shortest);
  describe("additive state risk", baselines.additive_state_risk);
  return baselines;
}

nlohmann::json baselines_json(const TaskPlan& plan, const PlanBaselines& baselines) {
  std::vector<Vec3> positions;
  positions.reserve(plan.contacts.waypoints.size());
  for (const PlannedWaypoint& waypoint : plan.contacts.waypoints) {
    positions.push_back(waypoint.position);
  }
  return {{"formal",
           {{"cost", "Eq 3.7, traverse-aware min-risk search"},
            {"feasible", true},
            {"reason", ""},
            {"risk", plan.breakdown.risk},
            {"length_m", polyline_length(positions)},
            {"waypoints", positions.size()},
            {"max_contacts", plan.contacts.max_contact_count},
            {"ms", plan.field_ms}}},
          {"shortest", path_json(baselines.shortest, "metres flown")},
          {"additive_state_risk",
           path_json(baselines.additive_state_risk,
                     "sum of state risks: locale elements and a straight tether's traverse "
                     "elements at each voxel entered")}};
}

}  // namespace tava
