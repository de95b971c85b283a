#include "tava/map/inflation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "map/map_test_support.hpp"
#include "tava/core/random.hpp"
#include "tava/map/distance_field.hpp"

namespace tava {
namespace {

// One obstacle in the middle of a 7^3 grid.
VoxelMap single_obstacle_map(double resolution) {
  VoxelMap map(GridGeometry{Vec3(1.0, -2.0, 0.0), resolution, Index3(7, 7, 7)});
  map.set(Index3(3, 3, 3), map.add_object({"post", {1, 2, 3}, false}));
  return map;
}

InflatedMask inflate(const VoxelMap& map, double radius) {
  return inflate_obstacles(map, compute_distance_field(map), radius);
}

// The slow, obviously correct rule: the distance from the voxel centre to every occupied
// voxel's cube.
bool sphere_touches_an_obstacle(const VoxelMap& map, const Index3& voxel, double radius) {
  const GridGeometry& grid = map.geometry();
  const Vec3 centre = grid.center(voxel);
  for (std::size_t other = 0; other < grid.voxel_count(); ++other) {
    if (!map.occupied(other)) continue;
    const Vec3 lo = grid.center(grid.voxel_of_index(other)) - Vec3::Constant(grid.resolution / 2);
    const Vec3 hi = lo + Vec3::Constant(grid.resolution);
    const Vec3 nearest = centre.cwiseMax(lo).cwiseMin(hi);
    if ((nearest - centre).norm() <= radius) return true;
  }
  return false;
}

TEST(InflateObstacles, GrowsByCubesNotCentres) {
  // Around one obstacle voxel: the sphere reaches the 6 face neighbours' cube at 0.5 voxel,
  // the 12 edge neighbours at 0.707, the 8 corner neighbours at 0.866.
  for (const double resolution : {0.1, 0.05, 0.4}) {
    SCOPED_TRACE(resolution);
    const VoxelMap map = single_obstacle_map(resolution);
    EXPECT_EQ(inflate(map, 0.0).blocked_count(), 1U);
    EXPECT_EQ(inflate(map, 0.4 * resolution).blocked_count(), 1U);
    EXPECT_EQ(inflate(map, 0.6 * resolution).blocked_count(), 7U);
    EXPECT_EQ(inflate(map, 0.8 * resolution).blocked_count(), 19U);
    EXPECT_EQ(inflate(map, 0.9 * resolution).blocked_count(), 27U);
  }
  // The staircase case: a 0.3 m UAV on 0.4 m voxels must not sit next to a wall voxel, whose
  // face is only 0.2 m from the neighbour's centre.
  EXPECT_EQ(inflate(single_obstacle_map(0.4), 0.3).blocked_count(), 19U);
}

TEST(InflateObstacles, MatchesTheExactSphereCubeRuleOnRandomMaps) {
  Rng rng = make_rng(3);
  // Radii off the exact ties (1.5, 2.5 voxels), where the margin rightly errs towards blocking.
  for (const double radius : {0.0, 0.07, 0.16, 0.26, 0.33, 0.43}) {
    const GridGeometry grid{Vec3(-0.3, 0.2, 0.0), 0.1, Index3(11, 9, 8)};
    const VoxelMap map = test_support::random_map(grid, 0.03, 2, rng);
    const InflatedMask mask = inflate(map, radius);
    ASSERT_EQ(mask.blocked.size(), grid.voxel_count());
    for (std::size_t index = 0; index < grid.voxel_count(); ++index) {
      const Index3 voxel = grid.voxel_of_index(index);
      EXPECT_EQ(mask.blocked[index], sphere_touches_an_obstacle(map, voxel, radius) ? 1 : 0)
          << "radius " << radius << " voxel " << voxel.transpose();
    }
  }
}

TEST(InflateObstacles, NothingIsBlockedWithoutObstacles) {
  const VoxelMap map(GridGeometry{Vec3::Zero(), 0.1, Index3(4, 4, 4)});
  EXPECT_EQ(inflate(map, 100.0).blocked_count(), 0U);
  EXPECT_EQ(inflate(map, 0.2).blocked_count(), 0U);
}

TEST(InflateObstacles, HugeRadiusBlocksEverything) {
  const VoxelMap map = single_obstacle_map(0.1);
  EXPECT_EQ(inflate(map, 1e300).blocked_count(), map.geometry().voxel_count());
  EXPECT_EQ(inflate(map, 1.0).blocked_count(), map.geometry().voxel_count());
}

TEST(InflateObstacles, RejectsBadRadiusAndMismatchedField) {
  const VoxelMap map = single_obstacle_map(0.1);
  const ScalarField distance = compute_distance_field(map);
  EXPECT_THROW(inflate_obstacles(map, distance, -0.01), std::invalid_argument);
  EXPECT_THROW(inflate_obstacles(map, distance, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  const VoxelMap other(GridGeometry{Vec3::Zero(), 0.1, Index3(4, 4, 4)});
  EXPECT_THROW(inflate_obstacles(other, distance, 0.2), std::invalid_argument);
}

TEST(Inflation, TheMaskAsAVoxelMapBlocksExactlyItsVoxels) {
  InflatedMask mask;
  mask.geometry = GridGeometry{Vec3::Zero(), 0.5, Index3(3, 2, 2)};
  mask.blocked = {0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 0, 1};
  const VoxelMap map = inflated_voxel_map(mask);
  ASSERT_EQ(map.object_count(), 1U);
  EXPECT_FALSE(map.object(1).tether_contact_allowed);
  for (std::size_t index = 0; index < mask.blocked.size(); ++index) {
    EXPECT_EQ(map.occupied(index), mask.blocked[index] != 0) << index;
  }
}

}  // namespace
}  // namespace tava
