// The optimized min-risk field against the straightforward first version (the reference):
// every voxel's cost, the expansions and the contact stacks met must agree.
#include "risk_search_reference.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "tava/core/random.hpp"
#include "tava/map/distance_field.hpp"
#include "tava/map/inflation.hpp"
#include "tava/map/visibility_field.hpp"
#include "tava/plan/moves.hpp"
#include "tava/plan/risk_costs.hpp"
#include "tava/plan/risk_search.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava::plan_detail::reference {
namespace {

// Random locale risk per voxel, action risk by move length and turn, traverse risk by tether
// length, contacts and elevation above the anchor (so every term of the label matters).
class RandomCosts final : public StepCostModel {
 public:
  RandomCosts(std::size_t voxels, Rng& rng) : locale_(voxels) {
    std::uniform_real_distribution<double> risk(0.0, 0.05);
    for (double& value : locale_) value = risk(rng);
  }
  double locale_cost(std::size_t voxel) const override { return -std::log1p(-locale_[voxel]); }
  double action_cost(int previous_move, int move) const override {
    const Vec3 now = move_offsets()[static_cast<std::size_t>(move)].cast<double>();
    double risk = 0.03 * now.norm();
    if (previous_move != kNoMove) {
      const Vec3 before = move_offsets()[static_cast<std::size_t>(previous_move)].cast<double>();
      risk += 0.01 * (1.0 - before.dot(now) / (before.norm() * now.norm()));
    }
    return -std::log1p(-risk);
  }
  double traverse_cost(const TetherState& tether) const override {
    return -std::log1p(-std::min(0.5, 0.01 * tether.length +
                                          0.03 * static_cast<double>(tether.contacts) +
                                          0.005 * std::abs(tether.anchor_elevation)));
  }

 private:
  std::vector<double> locale_;
};

// Returns how many contact stacks the search met.
std::size_t expect_same_field(const VoxelMap& map, const InflatedMask& free, const Vec3& reel,
                              const Vec3& start, const StepCostModel& costs,
                              const RiskSearchConfig& config, const std::string& label) {
  const RiskField field = compute_risk_field(map, free, reel, start, costs, config);
  const ReferenceField expected = reference_risk_field(map, free, reel, start, costs, config);
  const GridGeometry& geometry = map.geometry();
  std::size_t reached = 0;
  for (std::size_t index = 0; index < geometry.voxel_count(); ++index) {
    const std::optional<double> risk = field.risk_at(geometry.voxel_of_index(index));
    if (std::isinf(expected.voxel_cost[index])) {
      EXPECT_FALSE(risk.has_value()) << label << " voxel " << index;
      continue;
    }
    EXPECT_TRUE(risk.has_value()) << label << " voxel " << index;
    if (!risk) continue;
    EXPECT_NEAR(-std::log1p(-*risk), expected.voxel_cost[index], 1e-9)
        << label << " voxel " << index;
    ++reached;
  }
  EXPECT_EQ(field.reached_voxel_count(), reached) << label;
  EXPECT_EQ(field.expanded_count(), expected.expanded) << label;
  EXPECT_EQ(field.anchor_count(), expected.anchors) << label;
  EXPECT_GT(reached, 1U) << label;
  std::printf("%s: %zu voxels reached, %zu contact stacks\n", label.c_str(), reached,
              expected.anchors);
  return expected.anchors;
}

struct World {
  VoxelMap map;
  InflatedMask free;
};

// A grid at 1 m with random pillars (which allow contact) and random crates (which do not).
World random_world(const Index3& dims, int pillars, int crates, Rng& rng) {
  World world;
  world.map = VoxelMap(make_grid_geometry(Vec3::Zero(), dims.cast<double>(), 1.0));
  const ObjectId pillar = world.map.add_object({"pillar", {90, 90, 90}, true});
  const ObjectId crate = world.map.add_object({"crate", {150, 90, 40}, false});
  std::uniform_int_distribution<std::size_t> pick(1, world.map.geometry().voxel_count() - 1);
  for (int n = 0; n < pillars; ++n) world.map.set(pick(rng), pillar);
  for (int n = 0; n < crates; ++n) world.map.set(pick(rng), crate);
  world.free.geometry = world.map.geometry();
  world.free.blocked = world.map.occupancy();
  return world;
}

TEST(RiskSearchReference, SameFieldOnRandomGrids) {
  auto rng = make_rng(77);
  for (int trial = 0; trial < 12; ++trial) {
    const Index3 dims = trial % 3 == 0 ? Index3(9, 7, 1) : Index3(6, 5, 4);
    World world = random_world(dims, trial % 3 == 0 ? 8 : 14, 3, rng);
    world.map.set(std::size_t{0}, kFreeSpace);
    world.free.blocked[0] = 0;
    const RandomCosts costs(world.map.geometry().voxel_count(), rng);
    const Vec3 start = world.map.geometry().center(Index3::Zero());
    RiskSearchConfig config;
    config.traverse_aware = trial % 4 != 3;
    config.contacts.max_contacts = trial % 2 == 0 ? 2 : 4;
    config.contacts.max_tether_length = trial % 3 == 1 ? 6.0 : 50.0;
    config.max_risk = trial % 5 == 2 ? 0.6 : 0.999;
    expect_same_field(world.map, world.free, start, start, costs, config,
                      "trial " + std::to_string(trial));
  }
}

// A window of indoor-mockup at 0.1 m around the reel and the two columns, with the scenario's
// own risk model.
TEST(RiskSearchReference, SameFieldOnASliceOfIndoorMockup) {
  const Scenario scenario =
      load_scenario(std::string(TAVA_SOURCE_DIR) + "/scenarios/indoor-mockup.yaml");
  const VoxelMap full = build_map(scenario);
  const GridGeometry& whole = full.geometry();
  VoxelMap slice(make_grid_geometry(Vec3(2.4, 2.0, -0.1), Vec3(4.6, 4.0, 1.1), 0.1));
  for (const MapObject& object : full.objects()) slice.add_object(object);
  const GridGeometry& part = slice.geometry();
  for (std::size_t index = 0; index < part.voxel_count(); ++index) {
    const std::optional<Index3> voxel =
        whole.voxel_containing(part.center(part.voxel_of_index(index)));
    ASSERT_TRUE(voxel.has_value());
    slice.set(index, full.object_at(*voxel));
  }
  ASSERT_GT(slice.occupied_count(), 100U);
  const double radius = 0.15;  // a small UAV, so it fits between the columns and the clutter
  const ScalarField distance = compute_distance_field(slice);
  const ScalarField visibility = compute_visibility_field(slice, scenario.map.visibility);
  const InflatedMask free = inflate_obstacles(slice, distance, radius);
  const RiskModel model(scenario.risk);
  const RiskStepCosts costs(model, distance, visibility, radius);
  const Vec3 reel = scenario.ugv.reel_position();
  const Vec3 start = reel + Vec3(0.0, 0.0, 0.3);
  RiskSearchConfig config;
  config.contacts.max_tether_length = scenario.uav.max_tether_length;
  EXPECT_GT(expect_same_field(slice, free, reel, start, costs, config, "indoor-mockup slice"), 3U)
      << "the tether must wrap the columns in the slice";
}

}  // namespace
}  // namespace tava::plan_detail::reference
