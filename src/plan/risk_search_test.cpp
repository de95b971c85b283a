#include "tava/plan/risk_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "tava/core/error.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

// Costs like the paper's: random locale risk per voxel, action length proportional to the
// move's length, turn proportional to the angle between moves, tether length and contacts.
class TestCosts final : public StepCostModel {
 public:
  TestCosts(std::vector<double> locale_risk, double per_metre, double per_contact)
      : locale_risk_(std::move(locale_risk)), per_metre_(per_metre), per_contact_(per_contact) {}
  double locale_cost(std::size_t voxel) const override { return -std::log1p(-locale_risk_[voxel]); }
  double action_cost(int previous_move, int move) const override {
    const Vec3 now = move_offsets()[static_cast<std::size_t>(move)].cast<double>();
    double risk = 0.04 * now.norm();
    if (previous_move != kNoMove) {
      const Vec3 before = move_offsets()[static_cast<std::size_t>(previous_move)].cast<double>();
      const double angle =
          std::acos(std::clamp(before.dot(now) / (before.norm() * now.norm()), -1.0, 1.0));
      risk += 0.02 * angle / (std::numbers::pi / 4.0);
    }
    return -std::log1p(-risk);
  }
  double traverse_cost(const TetherState& tether) const override {
    return -std::log1p(-std::min(
        0.5, per_metre_ * tether.length + per_contact_ * static_cast<double>(tether.contacts)));
  }

 private:
  std::vector<double> locale_risk_;
  double per_metre_;
  double per_contact_;
};

struct TinyWorld {
  VoxelMap map;
  InflatedMask free;
};

// A grid of `dims` at 1 m with `obstacles` random occupied voxels (which allow contact).
TinyWorld random_world(const Index3& dims, int obstacles, Rng& rng) {
  TinyWorld world;
  world.map = VoxelMap(make_grid_geometry(Vec3::Zero(), dims.cast<double>(), 1.0));
  const ObjectId pillar = world.map.add_object({"pillar", {90, 90, 90}, true});
  std::uniform_int_distribution<std::size_t> pick(1, world.map.geometry().voxel_count() - 1);
  for (int n = 0; n < obstacles; ++n) world.map.set(pick(rng), pillar);
  world.free.geometry = world.map.geometry();
  world.free.blocked = world.map.occupancy();
  return world;
}

// Minimum cost over every simple path from the start voxel (index 0) to each voxel, by
// depth-first enumeration with path_cost as the oracle for each path.
std::vector<double> exhaustive_min_costs(const TinyWorld& world, const Vec3& reel,
                                         const StepCostModel& costs,
                                         const RiskSearchConfig& config) {
  const GridGeometry& geometry = world.map.geometry();
  std::vector<double> best(geometry.voxel_count(), std::numeric_limits<double>::infinity());
  std::vector<Index3> path = {Index3::Zero()};
  std::vector<std::uint8_t> on_path(geometry.voxel_count(), 0);
  on_path[0] = 1;
  std::function<void()> extend = [&] {
    const std::size_t last = geometry.index(path.back());
    best[last] = std::min(best[last], path_cost(world.map, reel, path, costs, config));
    for (const Index3& offset : move_offsets()) {
      const Index3 next = path.back() + offset;
      if (!geometry.contains(next)) continue;
      const std::size_t index = geometry.index(next);
      if (on_path[index] != 0 || world.free.blocked[index] != 0) continue;
      // The search's corner rule: every voxel of the move's box must be free.
      bool clear = true;
      for (int mask = 1; mask < 8; ++mask) {
        Index3 partial = Index3::Zero();
        bool subset = true;
        for (int axis = 0; axis < 3; ++axis) {
          if ((mask >> axis) & 1) {
            subset = subset && offset[axis] != 0;
            partial[axis] = offset[axis];
          }
        }
        if (subset) clear = clear && world.free.blocked[geometry.index(path.back() + partial)] == 0;
      }
      if (!clear) continue;
      on_path[index] = 1;
      path.push_back(next);
      extend();
      path.pop_back();
      on_path[index] = 0;
    }
  };
  extend();
  return best;
}

std::vector<double> random_locale(std::size_t count, Rng& rng) {
  std::uniform_real_distribution<double> risk(0.0, 0.05);
  std::vector<double> values(count);
  for (double& value : values) value = risk(rng);
  return values;
}

TEST(RiskSearch, ExactForLocaleAndActionElementsOnRandomGrids) {
  auto rng = make_rng(11);
  RiskSearchConfig config;
  config.traverse_aware = false;
  for (int trial = 0; trial < 12; ++trial) {
    const Index3 dims = trial % 2 == 0 ? Index3(4, 3, 1) : Index3(2, 2, 2);
    TinyWorld world = random_world(dims, trial % 2 == 0 ? 2 : 1, rng);
    world.map.set(std::size_t{0}, kFreeSpace);
    world.free.blocked[0] = 0;
    const TestCosts costs(random_locale(world.map.geometry().voxel_count(), rng), 0.0, 0.0);
    const Vec3 start = world.map.geometry().center(Index3::Zero());
    const RiskField field = compute_risk_field(world.map, world.free, start, start, costs, config);
    const std::vector<double> exhaustive = exhaustive_min_costs(world, start, costs, config);
    for (std::size_t index = 0; index < exhaustive.size(); ++index) {
      const Index3 voxel = world.map.geometry().voxel_of_index(index);
      const std::optional<double> risk = field.risk_at(voxel);
      if (std::isinf(exhaustive[index])) {
        EXPECT_FALSE(risk.has_value()) << "trial " << trial << " voxel " << index;
        continue;
      }
      ASSERT_TRUE(risk.has_value()) << "trial " << trial << " voxel " << index;
      EXPECT_NEAR(*risk, -std::expm1(-exhaustive[index]), 1e-12)
          << "trial " << trial << " voxel " << index;
    }
  }
}

TEST(RiskSearch, PathToReproducesTheFieldsRisk) {
  auto rng = make_rng(5);
  TinyWorld world = random_world(Index3(6, 5, 3), 8, rng);
  world.map.set(std::size_t{0}, kFreeSpace);
  world.free.blocked[0] = 0;
  const TestCosts costs(random_locale(world.map.geometry().voxel_count(), rng), 0.01, 0.03);
  const Vec3 start = world.map.geometry().center(Index3::Zero());
  const RiskField field = compute_risk_field(world.map, world.free, start, start, costs);
  std::size_t checked = 0;
  for (std::size_t index = 0; index < world.map.geometry().voxel_count(); ++index) {
    const Index3 voxel = world.map.geometry().voxel_of_index(index);
    const std::vector<FieldState> path = field.path_to(voxel);
    if (path.empty()) continue;
    std::vector<Index3> voxels;
    voxels.reserve(path.size());
    for (const FieldState& state : path) voxels.push_back(state.voxel);
    EXPECT_EQ(voxels.front(), Index3::Zero());
    EXPECT_EQ(voxels.back(), voxel);
    EXPECT_NEAR(-std::expm1(-path_cost(world.map, start, voxels, costs)), *field.risk_at(voxel),
                1e-12);
    EXPECT_NEAR(path.back().risk, *field.risk_at(voxel), 1e-12);
    for (std::size_t n = 1; n < path.size(); ++n) EXPECT_GE(path[n].risk, path[n - 1].risk);
    ++checked;
  }
  EXPECT_GT(checked, 50U);
}

// The traverse-dependent elements make the search approximate ([Xiao2020risk: the planner,
// Algorithm 2]); on small grids it must never beat the exhaustive optimum, and it lands close to
// it.
TEST(RiskSearch, TraverseAwareSearchAgainstExhaustiveSearch) {
  auto rng = make_rng(23);
  double worst_gap = 0.0;
  int compared = 0;
  int optimal = 0;
  for (int trial = 0; trial < 10; ++trial) {
    TinyWorld world = random_world(Index3(4, 3, 1), 2, rng);
    world.map.set(std::size_t{0}, kFreeSpace);
    world.free.blocked[0] = 0;
    const TestCosts costs(random_locale(world.map.geometry().voxel_count(), rng), 0.01, 0.03);
    const Vec3 start = world.map.geometry().center(Index3::Zero());
    const RiskField field = compute_risk_field(world.map, world.free, start, start, costs);
    const std::vector<double> exhaustive = exhaustive_min_costs(world, start, costs, {});
    for (std::size_t index = 0; index < exhaustive.size(); ++index) {
      const std::optional<double> risk = field.risk_at(world.map.geometry().voxel_of_index(index));
      if (!risk || std::isinf(exhaustive[index])) continue;
      const double best = -std::expm1(-exhaustive[index]);
      EXPECT_GE(*risk, best - 1e-12);
      worst_gap = std::max(worst_gap, *risk - best);
      optimal += *risk - best < 1e-12 ? 1 : 0;
      ++compared;
    }
  }
  EXPECT_GT(compared, 50);
  RecordProperty("compared", compared);
  RecordProperty("optimal", optimal);
  RecordProperty("worst_gap", std::to_string(worst_gap));
  std::printf("traverse-aware search: %d of %d voxels optimal, worst risk gap %.4f\n", optimal,
              compared, worst_gap);
  EXPECT_LT(worst_gap, 0.05);
}

TEST(RiskSearch, StartInAnObstacleIsInfeasible) {
  auto rng = make_rng(1);
  TinyWorld world = random_world(Index3(3, 3, 1), 0, rng);
  world.free.blocked[0] = 1;
  const TestCosts costs(std::vector<double>(9, 0.01), 0.0, 0.0);
  const Vec3 start = world.map.geometry().center(Index3::Zero());
  EXPECT_THROW(compute_risk_field(world.map, world.free, start, start, costs), InfeasibleError);
  EXPECT_THROW(compute_risk_field(world.map, world.free, start, Vec3(-5, 0, 0), costs),
               InfeasibleError);
}

// The cap prunes: along a corridor of 0.1 risk per voxel (and 0.04 per 1 m step) a cap of 0.5
// leaves the far voxels unreachable and counts the steps it refused; without a cap, none.
TEST(RiskSearch, TheRiskCapPrunesAndCountsTheStepsItRefused) {
  auto rng = make_rng(3);
  TinyWorld world = random_world(Index3(10, 1, 1), 0, rng);
  const TestCosts costs(std::vector<double>(10, 0.1), 0.0, 0.0);
  const Vec3 start = world.map.geometry().center(Index3::Zero());
  RiskSearchConfig config;
  const RiskField open = compute_risk_field(world.map, world.free, start, start, costs, config);
  EXPECT_EQ(open.capped_steps(), 0U);
  EXPECT_TRUE(open.risk_at(Index3(9, 0, 0)).has_value());
  config.max_risk = 0.5;
  const RiskField capped = compute_risk_field(world.map, world.free, start, start, costs, config);
  EXPECT_GT(capped.capped_steps(), 0U);
  std::size_t reached = 0;
  for (int x = 0; x < 10; ++x) {
    const std::optional<double> risk = capped.risk_at(Index3(x, 0, 0));
    if (!risk) continue;
    EXPECT_LE(*risk, 0.5);
    EXPECT_NEAR(*risk, *open.risk_at(Index3(x, 0, 0)), 1e-12);
    ++reached;
  }
  EXPECT_GT(reached, 1U);
  EXPECT_LT(reached, 10U);
  // A start riskier than the cap says so.
  config.max_risk = 0.05;
  try {
    compute_risk_field(world.map, world.free, start, start, costs, config);
    ADD_FAILURE() << "no InfeasibleError";
  } catch (const InfeasibleError& error) {
    EXPECT_NE(std::string(error.what()).find("exceeds the risk cap max_risk=0.05"),
              std::string::npos)
        << error.what();
  }
}

// A search stopped by its settle hook keeps what it settled exactly as the full field has it
// (risk and path, ties included) and reports every other voxel unreachable.
// Toward one goal the search is A*. For locale and action elements the goal's risk, and that
// of every voxel it settles, are the full field's (the bound is consistent). With the tether
// label, which keeps the first label to reach a component, the order of expansion matters,
// so the risks may differ in the last digits; the goal's stays within 1e-6.
TEST(RiskSearch, TowardAGoalSettlesFewerVoxelsWithTheSameRisks) {
  auto rng = make_rng(37);
  std::size_t settled_fewer = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const bool traverse_aware = trial % 2 == 1;
    TinyWorld world = random_world(Index3(9, 7, 3), 14, rng);
    world.map.set(std::size_t{0}, kFreeSpace);
    world.free.blocked[0] = 0;
    const GridGeometry& geometry = world.map.geometry();
    const std::size_t voxels = geometry.voxel_count();
    const TestCosts costs(random_locale(voxels, rng), traverse_aware ? 0.01 : 0.0,
                          traverse_aware ? 0.03 : 0.0);
    const Vec3 start = geometry.center(Index3::Zero());
    RiskSearchConfig config;
    config.traverse_aware = traverse_aware;
    const RiskField full = compute_risk_field(world.map, world.free, start, start, costs, config);
    // The goal: a reachable voxel far from the start.
    Index3 goal = Index3::Zero();
    for (std::size_t index = voxels; index-- > 0;) {
      if (full.risk_at(geometry.voxel_of_index(index))) {
        goal = geometry.voxel_of_index(index);
        break;
      }
    }
    config.goal = goal;
    const std::size_t goal_index = geometry.index(goal);
    config.on_settled = [goal_index](std::size_t voxel, double) { return voxel != goal_index; };
    const RiskField toward = compute_risk_field(world.map, world.free, start, start, costs, config);
    SCOPED_TRACE(testing::Message() << "trial " << trial);
    ASSERT_TRUE(toward.risk_at(goal).has_value());
    const double tolerance = traverse_aware ? 1e-6 : 1e-12;
    EXPECT_NEAR(*toward.risk_at(goal), *full.risk_at(goal), tolerance);
    const std::vector<FieldState> path = toward.path_to(goal);
    ASSERT_FALSE(path.empty());
    EXPECT_NEAR(path.back().risk, *toward.risk_at(goal), 1e-15);
    if (!traverse_aware) {
      for (std::size_t index = 0; index < voxels; ++index) {
        const Index3 voxel = geometry.voxel_of_index(index);
        if (const std::optional<double> risk = toward.risk_at(voxel)) {
          EXPECT_NEAR(*risk, *full.risk_at(voxel), 1e-12) << index;
        }
      }
    }
    EXPECT_LE(toward.reached_voxel_count(), full.reached_voxel_count());
    if (toward.reached_voxel_count() < full.reached_voxel_count()) ++settled_fewer;
  }
  EXPECT_GE(settled_fewer, 16U);
}

// The stop flag another thread sets ends the search at the next voxel settled; what was settled
// keeps the full field's risk, the rest is unreachable.
TEST(RiskSearch, AStopFlagEndsTheSearchAtTheNextSettledVoxel) {
  auto rng = make_rng(43);
  TinyWorld world = random_world(Index3(7, 6, 3), 12, rng);
  world.map.set(std::size_t{0}, kFreeSpace);
  world.free.blocked[0] = 0;
  const GridGeometry& geometry = world.map.geometry();
  const TestCosts costs(random_locale(geometry.voxel_count(), rng), 0.01, 0.03);
  const Vec3 start = geometry.center(Index3::Zero());
  const RiskField full = compute_risk_field(world.map, world.free, start, start, costs);
  ASSERT_GT(full.reached_voxel_count(), 20U);
  std::atomic<bool> stop{false};
  std::size_t settled = 0;
  RiskSearchConfig config;
  config.stop = &stop;
  config.on_settled = [&](std::size_t, double) {
    if (++settled == 10) stop = true;  // as if the operator's deadline passed now
    return true;
  };
  const RiskField stopped = compute_risk_field(world.map, world.free, start, start, costs, config);
  EXPECT_EQ(stopped.reached_voxel_count(), 10U);
  std::size_t with_risk = 0;
  for (std::size_t index = 0; index < geometry.voxel_count(); ++index) {
    const Index3 voxel = geometry.voxel_of_index(index);
    if (const std::optional<double> risk = stopped.risk_at(voxel)) {
      ++with_risk;
      EXPECT_EQ(*risk, *full.risk_at(voxel)) << index;
    }
  }
  EXPECT_EQ(with_risk, 10U);
  stop = true;  // set before it starts: nothing beyond the start
  EXPECT_EQ(
      compute_risk_field(world.map, world.free, start, start, costs, config).reached_voxel_count(),
      1U);
}

TEST(RiskSearch, StoppedSearchReportsOnlySettledVoxels) {
  auto rng = make_rng(31);
  for (int trial = 0; trial < 8; ++trial) {
    TinyWorld world = random_world(Index3(7, 6, 3), 12, rng);
    world.map.set(std::size_t{0}, kFreeSpace);
    world.free.blocked[0] = 0;
    const std::size_t voxels = world.map.geometry().voxel_count();
    // Odd trials: one locale risk everywhere, so many paths tie exactly.
    const std::vector<double> locale =
        trial % 2 == 0 ? random_locale(voxels, rng) : std::vector<double>(voxels, 0.01);
    const TestCosts costs(locale, 0.01, 0.03);
    const Vec3 start = world.map.geometry().center(Index3::Zero());
    const RiskField full = compute_risk_field(world.map, world.free, start, start, costs);
    const std::size_t stop_after = 5 + static_cast<std::size_t>(trial) * 7;
    std::vector<int> calls(voxels, 0);
    double last_cost = 0.0;
    RiskSearchConfig config;
    config.on_settled = [&](std::size_t voxel, double cost) {
      ++calls[voxel];
      EXPECT_GE(cost, last_cost);
      last_cost = cost;
      EXPECT_EQ(-std::expm1(-cost), *full.risk_at(world.map.geometry().voxel_of_index(voxel)));
      return std::count(calls.begin(), calls.end(), 1) < static_cast<long>(stop_after);
    };
    const RiskField stopped =
        compute_risk_field(world.map, world.free, start, start, costs, config);
    EXPECT_EQ(std::count(calls.begin(), calls.end(), 1), static_cast<long>(stop_after));
    EXPECT_EQ(std::count_if(calls.begin(), calls.end(), [](int n) { return n > 1; }), 0);
    std::size_t settled = 0;
    for (std::size_t index = 0; index < voxels; ++index) {
      const Index3 voxel = world.map.geometry().voxel_of_index(index);
      const std::optional<double> risk = stopped.risk_at(voxel);
      if (calls[index] != 0) {
        EXPECT_TRUE(risk.has_value()) << "trial " << trial << " " << index;
      }
      if (!risk) {
        EXPECT_TRUE(stopped.path_to(voxel).empty());
        continue;
      }
      ++settled;
      // Settled after the stop only at the stopping cost (the ties the search finishes).
      if (calls[index] == 0) {
        EXPECT_EQ(*risk, -std::expm1(-last_cost));
      }
      EXPECT_EQ(*risk, *full.risk_at(voxel)) << "trial " << trial << " voxel " << index;
      const std::vector<FieldState> path = stopped.path_to(voxel);
      const std::vector<FieldState> expected = full.path_to(voxel);
      ASSERT_EQ(path.size(), expected.size()) << "trial " << trial << " voxel " << index;
      for (std::size_t n = 0; n < path.size(); ++n) {
        EXPECT_EQ(path[n].voxel, expected[n].voxel);
        EXPECT_EQ(path[n].incoming_move, expected[n].incoming_move);
        EXPECT_EQ(path[n].risk, expected[n].risk);
      }
    }
    EXPECT_EQ(stopped.reached_voxel_count(), settled);
    EXPECT_GE(settled, stop_after);
    EXPECT_LT(settled, full.reached_voxel_count()) << "trial " << trial;
    EXPECT_LT(stopped.expanded_count(), full.expanded_count());
  }
}

}  // namespace
}  // namespace tava
