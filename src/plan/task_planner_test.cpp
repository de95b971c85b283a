// plan_task against the selection on the full min-risk field: the search stops early (reward
// at the destination) yet the best viewpoint, the runners-up, their risks, utilities and paths
// are the full field's.
#include "tava/plan/task_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "early_stop.hpp"
#include "tava/core/error.hpp"
#include "tava/core/random.hpp"
#include "tava/map/distance_field.hpp"
#include "tava/map/visibility_field.hpp"
#include "tava/plan/risk_costs.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava {
namespace {

// A map with its fields and risk model, as PlanningSetup builds them. The paper profile: its
// large per-state risks reach the trials' caps and risk floors on these small grids.
struct TestWorld {
  VoxelMap map;
  ScalarField distance;
  ScalarField visibility;
  InflatedMask free;
  RiskModel model{risk_profile(RiskProfile::kPaper)};
  Vec3 reel = Vec3::Zero();
  double radius = 0.15;
  double max_tether_length = 10.0;

  void compute_fields(const VisibilityConfig& visibility_config) {
    distance = compute_distance_field(map);
    visibility = compute_visibility_field(map, visibility_config);
    free = inflate_obstacles(map, distance, radius);
  }
  PlanningWorld planning() const {
    return {map,  free,   distance,          visibility,
            reel, radius, max_tether_length, model.exposure_for_step(distance.geometry.resolution)};
  }
};

// `count` candidates on random free voxels, rewards in [0.2, 1] with some repeated exactly
// (ties), one more on a blocked voxel and one on the start's voxel.
std::vector<ViewpointCandidate> random_candidates(const TestWorld& world, const Vec3& start,
                                                  std::size_t count, Rng& rng) {
  const GridGeometry& geometry = world.map.geometry();
  std::uniform_int_distribution<std::size_t> pick(0, geometry.voxel_count() - 1);
  std::uniform_real_distribution<double> reward(0.2, 1.0);
  std::vector<ViewpointCandidate> candidates;
  auto add = [&](const Index3& voxel, double value) {
    ViewpointCandidate candidate;
    candidate.voxel = voxel;
    candidate.position = geometry.center(voxel);
    candidate.reward = value;
    candidate.viewpoint_id = std::to_string(candidates.size());
    candidates.push_back(candidate);
  };
  add(*geometry.voxel_containing(start), reward(rng));
  bool blocked_added = false;
  while (candidates.size() < count) {
    const std::size_t index = pick(rng);
    const bool blocked = world.free.blocked[index] != 0;
    if (blocked && blocked_added) continue;
    blocked_added = blocked_added || blocked;
    const double value =
        candidates.size() % 5 == 4 ? candidates[candidates.size() / 2].reward : reward(rng);
    add(geometry.voxel_of_index(index), value);
  }
  return candidates;
}

void expect_same_choice(const ViewpointChoice& got, const ViewpointChoice& expected,
                        const std::string& label) {
  EXPECT_EQ(got.candidate.viewpoint_id, expected.candidate.viewpoint_id) << label;
  EXPECT_EQ(got.candidate.voxel, expected.candidate.voxel) << label;
  EXPECT_NEAR(got.risk, expected.risk, 1e-12) << label;
  EXPECT_EQ(got.risk, expected.risk) << label;
  EXPECT_EQ(got.utility, expected.utility) << label;
  EXPECT_EQ(got.reward, expected.reward) << label;
  ASSERT_EQ(got.path.size(), expected.path.size()) << label;
  for (std::size_t n = 0; n < got.path.size(); ++n) {
    EXPECT_EQ(got.path[n].voxel, expected.path[n].voxel) << label << " state " << n;
    EXPECT_EQ(got.path[n].incoming_move, expected.path[n].incoming_move) << label;
    EXPECT_EQ(got.path[n].risk, expected.path[n].risk) << label;
    EXPECT_EQ(got.path[n].tether.contacts, expected.path[n].tether.contacts) << label;
  }
}

struct Comparison {
  std::size_t full_expanded = 0;
  std::size_t planned_expanded = 0;
};

// plan_task against compute_risk_field + select_viewpoints with the same configuration.
Comparison expect_plan_as_full_field(const TestWorld& world, const Vec3& start,
                                     const std::vector<ViewpointCandidate>& candidates,
                                     const ScalarField& reward, const TaskPlannerConfig& config,
                                     const std::string& label) {
  RiskSearchConfig search = config.search;
  search.max_risk = std::min(search.max_risk, world.model.max_risk());
  search.contacts.max_tether_length =
      std::min(search.contacts.max_tether_length, world.max_tether_length);
  const RiskStepCosts costs(world.model, world.distance, world.visibility, world.radius);
  const RiskField full =
      compute_risk_field(world.map, world.free, world.reel, start, costs, search);
  const std::vector<ViewpointChoice> expected =
      select_viewpoints(full, candidates, reward, config.selection);
  Comparison comparison;
  comparison.full_expanded = full.expanded_count();
  if (expected.empty()) {
    EXPECT_THROW(plan_task(world.planning(), world.model, start, candidates, reward, config),
                 InfeasibleError)
        << label;
    comparison.planned_expanded = full.expanded_count();
    return comparison;
  }
  const TaskPlan plan = plan_task(world.planning(), world.model, start, candidates, reward, config);
  comparison.planned_expanded = plan.expanded_states;
  EXPECT_LE(plan.expanded_states, full.expanded_count()) << label;
  expect_same_choice(plan.best, expected.front(), label + " best");
  EXPECT_EQ(plan.alternatives.size() + 1, expected.size()) << label;
  for (std::size_t n = 0; n < plan.alternatives.size() && n + 1 < expected.size(); ++n) {
    expect_same_choice(plan.alternatives[n], expected[n + 1],
                       label + " alternative " + std::to_string(n));
  }
  if (config.selection.pareto_front) {
    const std::vector<ViewpointChoice> front =
        pareto_front(full, candidates, reward, config.selection);
    EXPECT_EQ(plan.pareto_front.size(), front.size()) << label;
    for (std::size_t n = 0; n < std::min(front.size(), plan.pareto_front.size()); ++n) {
      expect_same_choice(plan.pareto_front[n], front[n], label + " front " + std::to_string(n));
    }
  } else {
    EXPECT_TRUE(plan.pareto_front.empty()) << label;
  }
  return comparison;
}

// A grid at 0.4 m (the risk model's calibration step) with random pillars.
TestWorld random_test_world(const Index3& dims, int pillars, Rng& rng) {
  TestWorld world;
  world.map = VoxelMap(make_grid_geometry(Vec3::Zero(), dims.cast<double>() * 0.4, 0.4));
  const ObjectId pillar = world.map.add_object({"pillar", {90, 90, 90}, true});
  std::uniform_int_distribution<std::size_t> pick(1, world.map.geometry().voxel_count() - 1);
  for (int n = 0; n < pillars; ++n) world.map.set(pick(rng), pillar);
  world.radius = 0.1;
  VisibilityConfig visibility;
  visibility.ray_count = 16;
  visibility.threads = 1;
  world.compute_fields(visibility);
  return world;
}

// A random grid with the reel at its first voxel, `count` random candidates and a uniform
// reward field.
struct RandomTrial {
  TestWorld world;
  Vec3 start = Vec3::Zero();
  std::vector<ViewpointCandidate> candidates;
  ScalarField reward;
};
RandomTrial random_trial(std::size_t count, Rng& rng) {
  RandomTrial trial;
  trial.world = random_test_world(Index3(9, 7, 3), 20, rng);
  trial.start = trial.world.map.geometry().center(Index3::Zero());
  trial.world.map.set(std::size_t{0}, kFreeSpace);
  trial.world.free.blocked[0] = 0;
  trial.world.reel = trial.start;
  trial.candidates = random_candidates(trial.world, trial.start, count, rng);
  const GridGeometry& geometry = trial.world.map.geometry();
  trial.reward = {geometry, std::vector<float>(geometry.voxel_count(), 0.5F)};
  return trial;
}

TEST(TaskPlanner, EarlyStopGivesTheFullFieldsChoicesOnRandomGrids) {
  auto rng = make_rng(41);
  std::size_t stopped_early = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const RandomTrial random = random_trial(trial % 3 == 0 ? 3 : 25, rng);
    const TestWorld& world = random.world;
    TaskPlannerConfig config;
    config.selection.alternatives = static_cast<std::size_t>(trial % 5);
    // Some trials floor the risk high, so near candidates tie on utility and rank by risk.
    config.selection.min_risk = trial % 4 == 1 ? 0.2 : 1e-6;
    config.search.max_risk = trial % 3 == 2 ? 0.4 : 0.999;
    const Comparison result =
        expect_plan_as_full_field(world, random.start, random.candidates, random.reward, config,
                                  "trial " + std::to_string(trial));
    stopped_early += result.planned_expanded < result.full_expanded ? 1 : 0;
  }
  EXPECT_GE(stopped_early, 6U);
}

// By budget, and with the Pareto front, the early stop still gives the full field's choices and
// front; the front is the full field's (no candidate off it beats one on it on both counts).
TEST(TaskPlanner, BudgetAndParetoFrontAreTheFullFieldsOnRandomGrids) {
  auto rng = make_rng(53);
  std::size_t stopped_early = 0;
  std::size_t fronts = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const RandomTrial random = random_trial(trial % 4 == 0 ? 1 : 25, rng);
    const TestWorld& world = random.world;
    TaskPlannerConfig config;
    config.selection.alternatives = static_cast<std::size_t>(trial % 3);
    config.selection.rule = trial % 2 == 0 ? ViewpointRule::kBudget : ViewpointRule::kUtility;
    config.selection.risk_budget = 0.1 + 0.1 * static_cast<double>(trial % 5);
    config.selection.pareto_front = trial % 3 != 2;
    const Comparison result =
        expect_plan_as_full_field(world, random.start, random.candidates, random.reward, config,
                                  "trial " + std::to_string(trial));
    stopped_early += result.planned_expanded < result.full_expanded ? 1 : 0;
    fronts += config.selection.pareto_front ? 1 : 0;
  }
  EXPECT_GE(stopped_early, 4U);
  EXPECT_GE(fronts, 8U);
}

TEST(ViewpointSelection, ByBudgetTheHighestRewardWithinItAndTheFrontByRisk) {
  // Three candidates on a straight corridor of rising risk: rewards 0.5, 0.9, 0.7.
  TestWorld world;
  world.map = VoxelMap(make_grid_geometry(Vec3::Zero(), Vec3(4.0, 0.4, 0.4), 0.4));
  world.radius = 0.1;
  VisibilityConfig visibility;
  visibility.ray_count = 8;
  visibility.threads = 1;
  world.compute_fields(visibility);
  const GridGeometry& geometry = world.map.geometry();
  std::vector<ViewpointCandidate> candidates;
  for (const auto& [x, value] : {std::pair{2, 0.5}, std::pair{5, 0.9}, std::pair{8, 0.7}}) {
    ViewpointCandidate candidate;
    candidate.voxel = Index3(x, 0, 0);
    candidate.position = geometry.center(candidate.voxel);
    candidate.reward = value;
    candidate.viewpoint_id = std::to_string(x);
    candidates.push_back(candidate);
  }
  const RiskStepCosts costs(world.model, world.distance, world.visibility, world.radius);
  const Vec3 start = geometry.center(Index3::Zero());
  const RiskField field = compute_risk_field(world.map, world.free, start, start, costs);
  const ScalarField none{geometry, std::vector<float>(geometry.voxel_count(), 0.0F)};
  const double risk_2 = *field.risk_at(Index3(2, 0, 0));
  const double risk_5 = *field.risk_at(Index3(5, 0, 0));
  ASSERT_LT(risk_2, risk_5);
  SelectionConfig budget;
  budget.rule = ViewpointRule::kBudget;
  budget.risk_budget = 0.5 * (risk_2 + risk_5);  // admits only the nearest
  std::vector<ViewpointChoice> chosen = select_viewpoints(field, candidates, none, budget);
  ASSERT_EQ(chosen.size(), 1U);
  EXPECT_EQ(chosen[0].candidate.viewpoint_id, "2");
  budget.risk_budget = 1.0;  // admits all: the highest reward first
  chosen = select_viewpoints(field, candidates, none, budget);
  ASSERT_EQ(chosen.size(), 3U);
  EXPECT_EQ(chosen[0].candidate.viewpoint_id, "5");
  EXPECT_EQ(chosen[1].candidate.viewpoint_id, "8");
  budget.risk_budget = 0.5 * risk_2;
  EXPECT_TRUE(select_viewpoints(field, candidates, none, budget).empty());
  // The front: 2 (least risk), then 5 (more reward); 8 is riskier than 5 and less rewarding.
  const std::vector<ViewpointChoice> front = pareto_front(field, candidates, none);
  ASSERT_EQ(front.size(), 2U);
  EXPECT_EQ(front[0].candidate.viewpoint_id, "2");
  EXPECT_EQ(front[1].candidate.viewpoint_id, "5");
  EXPECT_LT(front[0].risk, front[1].risk);
  EXPECT_LT(front[0].reward, front[1].reward);
}

TEST(TaskPlanner, RewardAlongThePathSearchesTheWholeField) {
  auto rng = make_rng(43);
  TestWorld world = random_test_world(Index3(9, 7, 3), 20, rng);
  const Vec3 start = world.map.geometry().center(Index3::Zero());
  world.map.set(std::size_t{0}, kFreeSpace);
  world.free.blocked[0] = 0;
  world.reel = start;
  const std::vector<ViewpointCandidate> candidates = random_candidates(world, start, 25, rng);
  std::uniform_real_distribution<float> value(0.0F, 1.0F);
  ScalarField reward{world.map.geometry(), {}};
  reward.values.resize(world.map.geometry().voxel_count());
  for (float& entry : reward.values) entry = value(rng);
  TaskPlannerConfig config;
  for (const double discount : {0.0, 0.9}) {
    config.selection.discount = discount;
    EXPECT_FALSE(
        plan_detail::ViewpointEarlyStop(world.free, candidates, config.selection).enabled());
    const Comparison result = expect_plan_as_full_field(world, start, candidates, reward, config,
                                                        "discount " + std::to_string(discount));
    EXPECT_EQ(result.planned_expanded, result.full_expanded);
  }
  config.selection.discount = -1.0;
  const Comparison result =
      expect_plan_as_full_field(world, start, candidates, reward, config, "at the destination");
  EXPECT_LT(result.planned_expanded, result.full_expanded);
}

// A window of indoor-mockup at 0.1 m around the reel and the two columns, with the scenario's
// own risk model; candidates near and far (some behind the columns).
TEST(TaskPlanner, EarlyStopGivesTheFullFieldsChoicesOnASliceOfIndoorMockup) {
  const Scenario scenario =
      load_scenario(std::string(TAVA_SOURCE_DIR) + "/scenarios/indoor-mockup.yaml");
  const VoxelMap whole_map = build_map(scenario);
  const GridGeometry& whole = whole_map.geometry();
  TestWorld world;
  world.map = VoxelMap(make_grid_geometry(Vec3(2.4, 2.0, -0.1), Vec3(4.6, 4.0, 1.1), 0.1));
  for (const MapObject& object : whole_map.objects()) world.map.add_object(object);
  const GridGeometry& part = world.map.geometry();
  for (std::size_t index = 0; index < part.voxel_count(); ++index) {
    const std::optional<Index3> voxel =
        whole.voxel_containing(part.center(part.voxel_of_index(index)));
    ASSERT_TRUE(voxel.has_value());
    world.map.set(index, whole_map.object_at(*voxel));
  }
  world.model = RiskModel(scenario.risk);
  world.radius = 0.15;  // a small UAV, so it fits between the columns and the clutter
  world.max_tether_length = scenario.uav.max_tether_length;
  world.compute_fields(scenario.map.visibility);
  world.reel = scenario.ugv.reel_position();
  const Vec3 start = world.reel + Vec3(0.0, 0.0, 0.3);
  auto rng = make_rng(47);
  const std::vector<ViewpointCandidate> candidates = random_candidates(world, start, 300, rng);
  const ScalarField reward{part, std::vector<float>(part.voxel_count(), 0.5F)};
  // Without the start's own candidate too, so the best lies away from the start.
  const std::vector<ViewpointCandidate> away(candidates.begin() + 1, candidates.end());
  for (const std::size_t alternatives : {0U, 4U}) {
    for (const auto* set : {&candidates, &away}) {
      TaskPlannerConfig config;
      config.selection.alternatives = alternatives;
      const std::string label = std::to_string(alternatives) + " alternatives" +
                                (set == &away ? ", start not a candidate" : "");
      const Comparison result =
          expect_plan_as_full_field(world, start, *set, reward, config, label);
      EXPECT_LT(result.planned_expanded, result.full_expanded) << label;
      std::printf("indoor-mockup slice, %s: %zu of %zu components expanded\n", label.c_str(),
                  result.planned_expanded, result.full_expanded);
    }
  }
}

}  // namespace
}  // namespace tava
