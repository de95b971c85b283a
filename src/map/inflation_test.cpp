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
ScalarField single_obstacle_distance(double resolution) {
  VoxelMap map(GridGeometry{Vec3(1.0, -2.0, 0.0), resolution, Index3(7, 7, 7)});
  map.set(Index3(3, 3, 3), map.add_object({"post", {1, 2, 3}, false}));
  return compute_distance_field(map);
}

TEST(InflateObstacles, GrowsBallsOfVoxelsExactlyAtTheRadius) {
  // Voxels within r of the centre voxel: 1 (itself), then the 6 face, 12 edge and 8 corner
  // neighbours, then the 6 two voxels away along an axis. Radii that land exactly on a
  // neighbour's distance must include it, however the metres round.
  for (const double resolution : {0.1, 0.05, 0.3}) {
    SCOPED_TRACE(resolution);
    const ScalarField distance = single_obstacle_distance(resolution);
    EXPECT_EQ(inflate_obstacles(distance, 0.0).blocked_count(), 1U);
    EXPECT_EQ(inflate_obstacles(distance, 0.5 * resolution).blocked_count(), 1U);
    EXPECT_EQ(inflate_obstacles(distance, resolution).blocked_count(), 7U);
    EXPECT_EQ(inflate_obstacles(distance, std::sqrt(2.0) * resolution).blocked_count(), 19U);
    EXPECT_EQ(inflate_obstacles(distance, std::sqrt(3.0) * resolution).blocked_count(), 27U);
    EXPECT_EQ(inflate_obstacles(distance, 2.0 * resolution).blocked_count(), 33U);
  }
}

TEST(InflateObstacles, MatchesDirectDistanceTestsOnARandomMap) {
  const GridGeometry grid{Vec3::Zero(), 0.1, Index3(12, 9, 10)};
  Rng rng = make_rng(3);
  const VoxelMap map = test_support::random_map(grid, 0.03, 2, rng);
  const double radius = 0.25;  // 2.5 voxels: no voxel centre lies exactly that far
  const InflatedMask mask = inflate_obstacles(compute_distance_field(map), radius);
  EXPECT_EQ(mask.geometry.dims, grid.dims);
  ASSERT_EQ(mask.blocked.size(), grid.voxel_count());
  for (std::size_t index = 0; index < grid.voxel_count(); ++index) {
    const Index3 voxel = grid.voxel_of_index(index);
    bool near_obstacle = false;
    for (std::size_t other = 0; other < grid.voxel_count(); ++other) {
      if (map.occupied(other)) {
        near_obstacle = near_obstacle || (voxel - grid.voxel_of_index(other)).squaredNorm() <= 6;
      }
    }
    EXPECT_EQ(mask.blocked[index], near_obstacle ? 1 : 0) << voxel.transpose();
  }
}

TEST(InflateObstacles, NothingIsBlockedWithoutObstacles) {
  VoxelMap map(GridGeometry{Vec3::Zero(), 0.1, Index3(4, 4, 4)});
  EXPECT_EQ(inflate_obstacles(compute_distance_field(map), 100.0).blocked_count(), 0U);
}

TEST(InflateObstacles, HugeRadiusBlocksEverything) {
  const ScalarField distance = single_obstacle_distance(0.1);
  EXPECT_EQ(inflate_obstacles(distance, 1e300).blocked_count(), distance.values.size());
}

TEST(InflateObstacles, RejectsNegativeOrNaNRadius) {
  const ScalarField distance = single_obstacle_distance(0.1);
  EXPECT_THROW(inflate_obstacles(distance, -0.01), std::invalid_argument);
  EXPECT_THROW(inflate_obstacles(distance, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
}

}  // namespace
}  // namespace tava
