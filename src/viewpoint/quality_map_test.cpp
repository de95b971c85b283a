#include "tava/viewpoint/quality_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/test_constants.hpp"
#include "tava/map/distance_field.hpp"
#include "tava/map/ray_cast.hpp"

namespace tava {
namespace {

using test_support::kPi;

// Two study viewpoints 1.5 m from the task: in front (reward 1) and behind (reward 0.25).
QualityModel front_and_back() {
  QualityModel model;
  model.affordance = "manipulability";
  model.study_radius = 1.5;
  model.viewpoints.push_back({"front", Vec3::UnitX(), 1, -0.5, 1.0});
  model.viewpoints.push_back({"back", -Vec3::UnitX(), 2, 0.2, 0.25});
  return model;
}

VoxelMap empty_room() { return VoxelMap(make_grid_geometry({0, 0, 0}, {6, 4, 3}, 0.1)); }

InflatedMask inflate(const VoxelMap& map, double radius) {
  return inflate_obstacles(map, compute_distance_field(map), radius);
}

TEST(QualityMap, DirectionSelectsTheNearestViewpointByAngle) {
  const VoxelMap map = empty_room();
  const TaskFrame task({3.0, 2.0, 0.5}, 0.0);
  const QualityMap quality = compute_quality_map(map, inflate(map, 0.3), task, front_and_back());
  const GridGeometry& grid = map.geometry();
  // 1.5 m ahead of the task (world +x), and 1.5 m behind it.
  EXPECT_FLOAT_EQ(quality.reward.at(*grid.voxel_containing({4.52, 2.02, 0.52})), 1.0f);
  EXPECT_FLOAT_EQ(quality.reward.at(*grid.voxel_containing({1.52, 2.02, 0.52})), 0.25f);
  // Too near, too far, and below the task's horizontal plane: nothing.
  EXPECT_FLOAT_EQ(quality.reward.at(*grid.voxel_containing({3.52, 2.02, 0.52})), 0.0f);
  EXPECT_FLOAT_EQ(quality.reward.at(*grid.voxel_containing({0.02, 2.02, 2.9})), 0.0f);
  EXPECT_FLOAT_EQ(quality.reward.at(*grid.voxel_containing({4.52, 2.02, 0.12})), 0.0f);
  EXPECT_GT(quality.rejections.outside_band, 0U);
  EXPECT_GT(quality.rejections.below_ground, 0U);
  EXPECT_EQ(quality.rejections.blocked, 0U);
  EXPECT_EQ(quality.rejections.no_line_of_sight, 0U);
}

TEST(QualityMap, TheTaskHeadingTurnsTheHemisphere) {
  const VoxelMap map = empty_room();
  const TaskFrame task({3.0, 2.0, 0.5}, kPi / 2);  // the robot acts towards world +y
  const QualityMap quality = compute_quality_map(map, inflate(map, 0.3), task, front_and_back());
  const GridGeometry& grid = map.geometry();
  EXPECT_FLOAT_EQ(quality.reward.at(*grid.voxel_containing({3.02, 3.52, 0.52})), 1.0f);
  EXPECT_FLOAT_EQ(quality.reward.at(*grid.voxel_containing({3.02, 0.52, 0.52})), 0.25f);
}

TEST(QualityMap, HiddenAndInflatedVoxelsGetNothing) {
  VoxelMap map = empty_room();
  // A wall across x = 4.0 .. 4.2 between the task and its front viewpoints.
  const ObjectId wall = map.add_object({"wall", {200, 0, 0}, false});
  const GridGeometry& grid = map.geometry();
  for (int j = 0; j < grid.dims.y(); ++j) {
    for (int k = 0; k < grid.dims.z(); ++k) {
      map.set(Index3(40, j, k), wall);
      map.set(Index3(41, j, k), wall);
    }
  }
  const TaskFrame task({3.0, 2.0, 0.5}, 0.0);
  const InflatedMask inflated = inflate(map, 0.3);
  const QualityMap quality = compute_quality_map(map, inflated, task, front_and_back());
  EXPECT_FLOAT_EQ(quality.reward.at(*grid.voxel_containing({4.62, 2.02, 0.52})), 0.0f);
  EXPECT_GT(quality.rejections.no_line_of_sight, 0U);
  EXPECT_GT(quality.rejections.blocked, 0U);
  // Every candidate is free, in the band, and sees the task.
  ASSERT_FALSE(quality.candidates.empty());
  for (const ViewpointCandidate& candidate : quality.candidates) {
    EXPECT_EQ(inflated.blocked[grid.index(candidate.voxel)], 0);
    EXPECT_TRUE(line_of_sight(map, candidate.position, task.origin()).clear);
    EXPECT_GE(candidate.distance_to_task, 0.6 * 1.5);
    EXPECT_LE(candidate.distance_to_task, 2.0 * 1.5);
    EXPECT_LT(candidate.position.x(), 4.0);  // nothing behind the wall
  }
}

TEST(QualityMap, CandidatesAreRankedBestFirst) {
  const VoxelMap map = empty_room();
  const TaskFrame task({3.0, 2.0, 0.5}, 0.0);
  const QualityModel model = front_and_back();
  const QualityMap quality = compute_quality_map(map, inflate(map, 0.3), task, model);
  ASSERT_GT(quality.candidates.size(), 2U);
  EXPECT_DOUBLE_EQ(quality.candidates.front().reward, 1.0);
  EXPECT_EQ(quality.candidates.front().viewpoint_id, "front");
  for (std::size_t n = 1; n < quality.candidates.size(); ++n) {
    const ViewpointCandidate& a = quality.candidates[n - 1];
    const ViewpointCandidate& b = quality.candidates[n];
    ASSERT_GE(a.reward, b.reward);
    if (a.reward == b.reward) {
      EXPECT_LE(std::abs(a.distance_to_task - 1.5), std::abs(b.distance_to_task - 1.5));
    }
  }
}

TEST(QualityMap, RewardsFollowManifoldValues) {
  ViewpointTable table;
  table.viewpoints = {{"a", "front", 1.5, 0.0, 0.0, 2},
                      {"b", "back", 1.5, 0.0, kPi, 3},
                      {"c", "top", 1.5, kPi / 2, 0.0, 4},
                      {"d", "left", 2.5, 0.0, kPi / 2, 5}};
  AffordanceManifolds result;
  result.affordance = "reachability";
  result.viewpoints = {0, 1, 2};  // "d" was never observed
  result.clustering.rank_of = {1, 3, 2};
  result.clustering.manifolds = {{1, -0.5, {0}}, {2, 0.1, {2}}, {3, 0.6, {1}}};
  const QualityModel model = make_quality_model(table, result);
  ASSERT_EQ(model.viewpoints.size(), 3U);
  EXPECT_DOUBLE_EQ(model.viewpoints[0].reward, 1.0);
  EXPECT_NEAR(model.viewpoints[2].reward, 0.5 / 1.1, 1e-12);
  EXPECT_DOUBLE_EQ(model.viewpoints[1].reward, 0.0);
  EXPECT_TRUE(model.viewpoints[1].direction.isApprox(-Vec3::UnitX()));
  EXPECT_TRUE(model.viewpoints[2].direction.isApprox(Vec3::UnitZ(), 1e-12));
  EXPECT_DOUBLE_EQ(model.study_radius, 1.5);

  result.clustering.manifolds = {{1, 0.3, {0, 1, 2}}};
  result.clustering.rank_of = {1, 1, 1};
  for (const ViewpointReward& viewpoint : make_quality_model(table, result).viewpoints) {
    EXPECT_DOUBLE_EQ(viewpoint.reward, 1.0);  // one manifold: all equally good
  }
  result.viewpoints.clear();
  EXPECT_THROW(make_quality_model(table, result), std::invalid_argument);
}

TEST(QualityMap, RefusesMismatchedMaskAndEmptyModel) {
  const VoxelMap map = empty_room();
  const VoxelMap other(make_grid_geometry({0, 0, 0}, {1, 1, 1}, 0.1));
  const TaskFrame task({3.0, 2.0, 0.5}, 0.0);
  EXPECT_THROW(compute_quality_map(map, inflate(other, 0.3), task, front_and_back()),
               std::invalid_argument);
  EXPECT_THROW(compute_quality_map(map, inflate(map, 0.3), task, QualityModel{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace tava
