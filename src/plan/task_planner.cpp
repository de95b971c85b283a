#include "tava/plan/task_planner.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "early_stop.hpp"
#include "tava/core/error.hpp"
#include "tava/core/stopwatch.hpp"
#include "tava/map/ray_cast.hpp"
#include "tava/plan/risk_costs.hpp"

namespace tava {

namespace {

std::vector<Vec3> positions_of(const std::vector<FieldState>& path) {
  std::vector<Vec3> positions;
  positions.reserve(path.size());
  for (const FieldState& state : path) positions.push_back(state.position);
  return positions;
}

// The tether of one waypoint, segment by segment (reel, contacts, UAV): through free space on
// the real map, keeping the clearance from objects that forbid contact, and the free segment
// the wrap margin the world's rule applies.
void validate_tether(const PlanningWorld& world, const PlannedWaypoint& waypoint, std::size_t n) {
  for (std::size_t c = 0; c < waypoint.stack.size(); ++c) {
    const Vec3& from = waypoint.stack[c].point;
    const bool last = c + 1 == waypoint.stack.size();
    const Vec3& to = last ? waypoint.position : waypoint.stack[c + 1].point;
    if (const LineOfSight sight = line_of_sight(world.map, from, to); !sight) {
      throw InfeasibleError(fmt::format("waypoint {}: the tether passes through '{}'", n,
                                        world.map.object(sight.blocker.object).name));
    }
    if (world.tether_clearance != nullptr) {
      if (const ObjectId object = world.tether_clearance->violated_by(from, to, !last);
          object != kFreeSpace) {
        throw InfeasibleError(fmt::format(
            "waypoint {}: the tether passes within {} m of '{}', which does not allow tether "
            "contact",
            n, world.tether_clearance->margin(), world.map.object(object).name));
      }
    }
    if (last && world.wrap_margin != nullptr) {
      if (const std::optional<WanderContact> edge = world.wrap_margin->violated_by(from, to)) {
        throw InfeasibleError(
            fmt::format("waypoint {}: {}", n, world.wrap_margin->describe(*edge)));
      }
    }
  }
}

}  // namespace

std::vector<RiskState> risk_states_of(const PlanningWorld& world, const ContactPlan& plan) {
  std::vector<RiskState> states;
  states.reserve(plan.waypoints.size());
  for (const PlannedWaypoint& waypoint : plan.waypoints) {
    const std::optional<Index3> voxel = world.distance.geometry.voxel_containing(waypoint.position);
    if (!voxel) throw InfeasibleError("a waypoint lies outside the map");
    RiskState state = locale_risk_state(world.distance, world.visibility, world.uav_radius, *voxel);
    state.position = waypoint.position;
    state.tether_length = waypoint.static_length + waypoint.effective_length;
    state.contact_count = static_cast<int>(waypoint.contact_count());
    state.anchor_elevation = to_tether(waypoint.position - waypoint.active().point).elevation;
    state.exposure = world.state_exposure;
    states.push_back(state);
  }
  return states;
}

void validate_plan(const PlanningWorld& world, const ContactPlan& plan) {
  const GridGeometry& geometry = world.free.geometry;
  const VoxelMap inflated = inflated_voxel_map(world.free);
  for (std::size_t n = 0; n < plan.waypoints.size(); ++n) {
    const PlannedWaypoint& waypoint = plan.waypoints[n];
    const std::optional<Index3> voxel = geometry.voxel_containing(waypoint.position);
    if (!voxel) throw InfeasibleError(fmt::format("waypoint {} lies outside the map", n));
    if (world.free.blocked[geometry.index(*voxel)] != 0) {
      throw InfeasibleError(fmt::format(
          "waypoint {} lies within the UAV's radius ({} m) of an obstacle", n, world.uav_radius));
    }
    if (n > 0 && !line_of_sight(inflated, plan.waypoints[n - 1].position, waypoint.position)) {
      throw InfeasibleError(
          fmt::format("the segment to waypoint {} crosses the inflated obstacles", n));
    }
    const double length = waypoint.static_length + waypoint.effective_length;
    if (length > world.max_tether_length + 1e-9) {
      throw InfeasibleError(
          fmt::format("waypoint {} needs {:.2f} m of tether; the reel holds "
                      "{:.2f} m",
                      n, length, world.max_tether_length));
    }
    for (const ContactPoint& contact : waypoint.stack) {
      if (contact.object != kFreeSpace &&
          !world.map.object(contact.object).tether_contact_allowed) {
        throw InfeasibleError(
            fmt::format("waypoint {}: the tether touches '{}', which does not "
                        "allow tether contact",
                        n, world.map.object(contact.object).name));
      }
    }
    validate_tether(world, waypoint, n);
  }
}

namespace {

// The min-risk field with `search` and the ranked choices it gives; `plan` receives the search's
// counts and times, added to what it has. InfeasibleError when no candidate is left, saying what
// bounded the search.
std::vector<ViewpointChoice> search_and_rank(const PlanningWorld& world, const RiskStepCosts& costs,
                                             const Vec3& start,
                                             const std::vector<ViewpointCandidate>& candidates,
                                             const ScalarField& reward,
                                             const TaskPlannerConfig& config,
                                             RiskSearchConfig search, TaskPlan& plan) {
  // Stop the search once no candidate it has not settled can enter the ranking: the choices
  // are those of the full field (early_stop.hpp).
  plan_detail::ViewpointEarlyStop early_stop(world.free, candidates, config.selection);
  if (early_stop.enabled()) {
    if (search.on_settled) {
      search.on_settled = [&early_stop, caller = search.on_settled](std::size_t voxel,
                                                                    double cost) {
        const bool caller_goes_on = caller(voxel, cost);
        return early_stop.on_settled(voxel, cost) && caller_goes_on;
      };
    } else {
      search.on_settled = early_stop.hook();
      // One destination (a manual viewpoint): A* toward it, stopped when it settles. (The
      // budget's stop needs the search's risk order.)
      if (candidates.size() == 1 && !search.goal &&
          config.selection.rule == ViewpointRule::kUtility) {
        search.goal = candidates.front().voxel;
      }
    }
  }
  auto clock = std::chrono::steady_clock::now();
  const RiskField field =
      compute_risk_field(world.map, world.free, world.reel, start, costs, search);
  plan.field_ms += milliseconds_since(clock);
  plan.expanded_states += field.expanded_count();
  plan.reached_voxels = field.reached_voxel_count();

  clock = std::chrono::steady_clock::now();
  std::vector<ViewpointChoice> choices =
      select_viewpoints(field, candidates, reward, config.selection);
  if (config.selection.pareto_front) {
    plan.pareto_front = pareto_front(field, candidates, reward, config.selection);
  }
  plan.selection_ms += milliseconds_since(clock);
  if (choices.empty() && config.selection.rule == ViewpointRule::kBudget &&
      !select_viewpoints(field, candidates, reward, SelectionConfig{}).empty()) {
    throw InfeasibleError(fmt::format(
        "no viewpoint candidate reachable from ({:.2f}, {:.2f}, {:.2f}) is within the risk "
        "budget {}: raise the budget, or choose by utility",
        start.x(), start.y(), start.z(), config.selection.risk_budget));
  }
  if (choices.empty()) {
    const std::string none = fmt::format(
        "none of the {} viewpoint candidates is reachable from ({:.2f}, {:.2f}, {:.2f})",
        candidates.size(), start.x(), start.y(), start.z());
    // Steps refused at the cap say that a riskier path might have reached one; with none,
    // only the tether's length and contact rules bound the search.
    if (field.capped_steps() > 0) {
      throw InfeasibleError(fmt::format(
          "the risk cap max_risk={} limits the plan: {}; the search refused {} steps whose path "
          "risk would exceed the cap (the risk configuration's max_risk; the tether's {:.1f} m "
          "may bound it too)",
          search.max_risk, none, field.capped_steps(), world.max_tether_length));
    }
    const double margin =
        search.contacts.clearance != nullptr ? search.contacts.clearance->margin() : 0.0;
    const WrapMargin* wrap = search.contacts.wrap_margin;
    throw InfeasibleError(fmt::format(
        "{} within the tether's {:.1f} m and its contact rules (at most {} contacts, only on "
        "objects that allow them, {} m clear of the others, the UAV {} m from wrapping an edge "
        "the plan does not wrap, off corners and edge ends by {} m{}); the risk cap max_risk={} "
        "refused no step",
        none, world.max_tether_length, search.contacts.max_contacts, margin,
        wrap != nullptr ? wrap->applied() : 0.0, search.contacts.edge_end_margin,
        search.contacts.level_edge_contacts ? "" : ", never on level edges", search.max_risk));
  }
  return choices;
}

}  // namespace

ContactPlannerConfig contact_rules_within(const PlanningWorld& world,
                                          ContactPlannerConfig contacts) {
  if (contacts.clearance == nullptr) contacts.clearance = world.tether_clearance;
  if (contacts.wrap_margin == nullptr) contacts.wrap_margin = world.wrap_margin;
  contacts.edge_end_margin = std::max(contacts.edge_end_margin, world.edge_end_margin);
  contacts.level_edge_contacts = contacts.level_edge_contacts && world.level_edge_contacts;
  contacts.max_tether_length = std::min(contacts.max_tether_length, world.max_tether_length);
  return contacts;
}

TaskPlan plan_task(const PlanningWorld& world, const RiskModel& model, const Vec3& start,
                   const std::vector<ViewpointCandidate>& candidates, const ScalarField& reward,
                   const TaskPlannerConfig& config) {
  const double exposure = model.exposure_for_step(world.distance.geometry.resolution);
  if (std::abs(world.state_exposure - exposure) > 1e-12 * exposure) {
    throw std::invalid_argument(
        fmt::format("plan_task: the world's state exposure {} is not the risk model's {} for "
                    "this grid",
                    world.state_exposure, exposure));
  }
  RiskSearchConfig search = config.search;
  search.max_risk = std::min(search.max_risk, model.max_risk());  // the tighter cap
  search.contacts = contact_rules_within(world, search.contacts);
  const RiskStepCosts costs(model, world.distance, world.visibility, world.uav_radius);
  TaskPlan plan;
  std::vector<ViewpointChoice> choices;
  WrapMargin approaching;
  try {
    choices = search_and_rank(world, costs, start, candidates, reward, config, search, plan);
  } catch (const InfeasibleError& error) {
    // Every wrap is approached through states closer to its edge than one search step: on a
    // grid finer than the margin none could be planned. Once more with the approach margin.
    const WrapMargin* rule = search.contacts.wrap_margin;
    if (rule == nullptr || !(rule->approach_margin() < rule->applied())) throw;
    const std::string first_reason = error.what();
    spdlog::info("no plan keeps the wrap margin of {} m ({}); planning again with {} m",
                 rule->applied(), first_reason, rule->approach_margin());
    approaching = rule->approaching();
    search.contacts.wrap_margin = &approaching;
    try {
      choices = search_and_rank(world, costs, start, candidates, reward, config, search, plan);
    } catch (const InfeasibleError&) {
      throw InfeasibleError(first_reason);  // what bounded the search with the full margin
    }
  }
  plan.best = std::move(choices.front());
  plan.alternatives.assign(std::make_move_iterator(choices.begin() + 1),
                           std::make_move_iterator(choices.end()));
  plan.contacts =
      plan_contacts(world.map, world.reel, positions_of(plan.best.path), search.contacts);
  PlanningWorld as_planned = world;  // with the wrap margin the plan keeps
  as_planned.wrap_margin = search.contacts.wrap_margin;
  plan.wrap_margin =
      search.contacts.wrap_margin != nullptr ? search.contacts.wrap_margin->applied() : 0.0;
  validate_plan(as_planned, plan.contacts);
  plan.breakdown = evaluate_path_risk(model, risk_states_of(world, plan.contacts));
  plan.element_names = model.element_names();
  return plan;
}

}  // namespace tava
