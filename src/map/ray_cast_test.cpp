#include "tava/map/ray_cast.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "map/map_reference.hpp"
#include "map/map_test_support.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Binary-exact geometry, so that points on voxel faces are exactly on them.
GridGeometry exact_grid(const Index3& dims) { return {Vec3(-1.0, 0.5, 2.0), 0.25, dims}; }

void expect_same_hit(const RayHit& fast, const RayHit& slow) {
  ASSERT_EQ(fast.hit, slow.hit);
  if (!fast.hit) {
    return;
  }
  EXPECT_EQ(fast.voxel, slow.voxel);
  EXPECT_EQ(fast.object, slow.object);
  EXPECT_NEAR(fast.distance, slow.distance, 1e-9);
  EXPECT_LT((fast.point - slow.point).norm(), 1e-9);
}

Vec3 random_direction(Rng& rng) {
  std::normal_distribution<double> normal;
  return {normal(rng), normal(rng), normal(rng)};
}

TEST(CastRay, MatchesExactEnumerationOnRandomRays) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int hits = 0;
  int from_outside = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    Rng rng = make_rng(seed);
    std::uniform_int_distribution<int> size(1, 14);
    const GridGeometry grid{Vec3(unit(rng), -unit(rng), 0.0), 0.1 + unit(rng),
                            Index3(size(rng), size(rng), size(rng))};
    const VoxelMap map = test_support::random_map(grid, 0.3 * unit(rng), 3, rng);
    const Vec3 extent = grid.max_corner() - grid.origin;
    for (int ray = 0; ray < 300; ++ray) {
      // Origins in a box 1.5 times the grid's size, so 2 in 3 start outside it.
      const Vec3 origin = grid.origin - 0.25 * extent +
                          1.5 * extent.cwiseProduct(Vec3(unit(rng), unit(rng), unit(rng)));
      const Vec3 direction = random_direction(rng);
      const double range = ray % 5 == 0 ? kInfinity : 3.0 * extent.norm() * unit(rng);
      SCOPED_TRACE(testing::Message() << "seed " << seed << " ray " << ray);
      const RayHit fast = cast_ray(map, origin, direction, range);
      expect_same_hit(fast, reference::cast_ray(map, origin, direction, range));
      hits += fast.hit ? 1 : 0;
      from_outside += grid.contains_point(origin) ? 0 : 1;
    }
  }
  // The comparison means something only if both outcomes and both kinds of origin occur.
  EXPECT_GT(hits, 1000);
  EXPECT_LT(hits, 8000);
  EXPECT_GT(from_outside, 5000);
}

// Origins on voxel corners, edges and faces; directions along axes, face diagonals and space
// diagonals, which cross several faces at exactly the same time. (Along other directions such
// ties are rounding's to break, differently in the walk and in the enumeration.)
TEST(CastRay, MatchesExactEnumerationOnAxisAlignedAndDiagonalRays) {
  const std::vector<Vec3> directions = {
      {1, 0, 0},  {-1, 0, 0}, {0, 1, 0},  {0, -1, 0}, {0, 0, 1},   {0, 0, -1},  {1, 1, 0},
      {1, -1, 0}, {0, -1, 1}, {-1, 0, 1}, {1, 1, 1},  {-1, 1, -1}, {1, -1, -1}, {-1, -1, 0}};
  Rng rng = make_rng(11);
  const GridGeometry grid = exact_grid(Index3(9, 7, 8));
  const VoxelMap map = test_support::random_map(grid, 0.1, 2, rng);
  // Grid coordinates in quarter voxels from -1 to dims + 1: on faces half of the time.
  std::uniform_int_distribution<int> quarter(-4, 40);
  int hits = 0;
  for (int ray = 0; ray < 3000; ++ray) {
    Vec3 origin;
    for (int axis = 0; axis < 3; ++axis) {
      origin[axis] = grid.origin[axis] + quarter(rng) * 0.25 * grid.resolution;
    }
    const Vec3& direction = directions[static_cast<std::size_t>(ray) % directions.size()];
    SCOPED_TRACE(testing::Message() << "ray " << ray << " from " << origin.transpose());
    const RayHit fast = cast_ray(map, origin, direction, 2.3);
    expect_same_hit(fast, reference::cast_ray(map, origin, direction, 2.3));
    hits += fast.hit ? 1 : 0;
  }
  EXPECT_GT(hits, 300);
}

TEST(CastRay, RayAlongAFaceBelongsToTheVoxelAbove) {
  const GridGeometry grid{Vec3::Zero(), 1.0, Index3(4, 4, 8)};
  VoxelMap map(grid);
  const ObjectId below = map.add_object({"below", {}, false});
  const ObjectId above = map.add_object({"above", {}, false});
  // The ray runs along the edge x = 2, y = 2: the voxels with lower x or y only touch it.
  map.set(Index3(1, 2, 3), below);
  map.set(Index3(2, 1, 4), below);
  map.set(Index3(1, 1, 5), below);
  map.set(Index3(2, 2, 6), above);
  const RayHit hit = cast_ray(map, Vec3(2.0, 2.0, 0.5), Vec3(0, 0, 1), kInfinity);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.object, above);
  EXPECT_EQ(hit.voxel, Index3(2, 2, 6));
  EXPECT_DOUBLE_EQ(hit.distance, 5.5);
  EXPECT_EQ(hit.point, Vec3(2.0, 2.0, 6.0));
}

TEST(CastRay, DiagonalThroughAnEdgeSkipsTheVoxelsItOnlyTouches) {
  VoxelMap map(GridGeometry{Vec3::Zero(), 1.0, Index3(4, 4, 1)});
  const ObjectId post = map.add_object({"post", {}, false});
  map.set(Index3(1, 0, 0), post);  // touched at the edge (1, 1) only
  map.set(Index3(0, 1, 0), post);
  EXPECT_FALSE(cast_ray(map, Vec3(0.5, 0.5, 0.5), Vec3(1, 1, 0), kInfinity).hit);
  map.set(Index3(2, 2, 0), post);
  const RayHit hit = cast_ray(map, Vec3(0.5, 0.5, 0.5), Vec3(1, 1, 0), kInfinity);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.voxel, Index3(2, 2, 0));
  EXPECT_NEAR(hit.distance, 1.5 * std::sqrt(2.0), 1e-12);
}

TEST(CastRay, ReportsTheEntryPointDistanceAndObject) {
  VoxelMap map(GridGeometry{Vec3(10.0, 0.0, 0.0), 0.5, Index3(10, 4, 4)});
  const ObjectId near_box = map.add_object({"near", {}, false});
  const ObjectId far_box = map.add_object({"far", {}, false});
  map.set(Index3(6, 1, 1), near_box);
  map.set(Index3(8, 1, 1), far_box);
  const RayHit hit = cast_ray(map, Vec3(10.25, 0.75, 0.75), Vec3(3, 0, 0), 10.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.object, near_box);
  EXPECT_EQ(hit.voxel, Index3(6, 1, 1));
  EXPECT_DOUBLE_EQ(hit.distance, 2.75);
  EXPECT_LT((hit.point - Vec3(13.0, 0.75, 0.75)).norm(), 1e-12);
}

TEST(CastRay, StartingInsideAnObstacleHitsAtDistanceZero) {
  VoxelMap map(GridGeometry{Vec3::Zero(), 1.0, Index3(3, 3, 3)});
  const ObjectId box = map.add_object({"box", {}, false});
  map.set(Index3(1, 1, 1), box);
  const Vec3 origin(1.3, 1.6, 1.2);
  const RayHit hit = cast_ray(map, origin, Vec3(0, 1, 0), 5.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.distance, 0.0);
  EXPECT_EQ(hit.point, origin);
  EXPECT_EQ(hit.voxel, Index3(1, 1, 1));
  // Also with no range at all.
  EXPECT_TRUE(cast_ray(map, origin, Vec3(0, 1, 0), 0.0).hit);
}

TEST(CastRay, EntersFromOutsideAtTheGridBoundary) {
  VoxelMap map(GridGeometry{Vec3::Zero(), 1.0, Index3(4, 4, 4)});
  const ObjectId wall = map.add_object({"wall", {}, false});
  for (int j = 0; j < 4; ++j) {
    for (int k = 0; k < 4; ++k) {
      map.set(Index3(3, j, k), wall);
    }
  }
  // From beyond the max x face, heading back in: the wall is the first voxel.
  const RayHit back = cast_ray(map, Vec3(7.0, 1.5, 2.5), Vec3(-1, 0, 0), 100.0);
  ASSERT_TRUE(back.hit);
  EXPECT_EQ(back.voxel, Index3(3, 1, 2));
  EXPECT_DOUBLE_EQ(back.distance, 3.0);
  // From below the min corner, slanted.
  const RayHit slanted = cast_ray(map, Vec3(-2.0, -1.0, 1.5), Vec3(2, 1, 0), 100.0);
  ASSERT_TRUE(slanted.hit);
  EXPECT_EQ(slanted.voxel, Index3(3, 1, 1));
  EXPECT_NEAR(slanted.distance, std::sqrt(5.0) * 2.5, 1e-12);
  // Heading away, missing the grid, or too short to reach it.
  EXPECT_FALSE(cast_ray(map, Vec3(7.0, 1.5, 2.5), Vec3(1, 0, 0), 100.0).hit);
  EXPECT_FALSE(cast_ray(map, Vec3(7.0, 5.5, 2.5), Vec3(-1, 0, 0), 100.0).hit);
  EXPECT_FALSE(cast_ray(map, Vec3(7.0, 1.5, 2.5), Vec3(-1, 0, 0), 2.9).hit);
}

TEST(CastRay, StopsAtMaxRangeAndWhereTheGridEnds) {
  VoxelMap map(GridGeometry{Vec3::Zero(), 1.0, Index3(8, 1, 1)});
  map.set(Index3(5, 0, 0), map.add_object({"box", {}, false}));
  const Vec3 origin(0.5, 0.5, 0.5);
  EXPECT_FALSE(cast_ray(map, origin, Vec3(1, 0, 0), 4.4).hit);
  EXPECT_TRUE(cast_ray(map, origin, Vec3(1, 0, 0), 4.5).hit);  // entered exactly at the range
  EXPECT_FALSE(cast_ray(map, origin, Vec3(-1, 0, 0), kInfinity).hit);
  EXPECT_FALSE(cast_ray(map, origin, Vec3(0, 0, 1), kInfinity).hit);
}

// A direction component too small to invert must not stall the walk (0 * inf is NaN).
TEST(CastRay, VanishingDirectionComponentsActAsZero) {
  VoxelMap map(GridGeometry{Vec3::Zero(), 1.0, Index3(6, 3, 3)});
  map.set(Index3(4, 1, 1), map.add_object({"box", {}, false}));
  const Vec3 origin(0.5, 1.0, 1.5);  // on the face y = 1
  for (const double tiny : {1e-310, -1e-310, 1e-300}) {
    const RayHit hit = cast_ray(map, origin, Vec3(1.0, tiny, 0.0), 100.0);
    ASSERT_TRUE(hit.hit) << tiny;
    EXPECT_EQ(hit.voxel, Index3(4, 1, 1));
    EXPECT_DOUBLE_EQ(hit.distance, 3.5);
    EXPECT_FALSE(cast_ray(map, origin, Vec3(-1.0, tiny, 0.0), 100.0).hit);
  }
}

TEST(CastRay, FarAwayOriginsStillEnterTheGrid) {
  VoxelMap map(GridGeometry{Vec3::Zero(), 1.0, Index3(4, 3, 3)});
  map.set(Index3(3, 1, 1), map.add_object({"box", {}, false}));
  const RayHit hit = cast_ray(map, Vec3(1e6, 1.5, 1.5), Vec3(-1, 0, 0), kInfinity);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.voxel, Index3(3, 1, 1));
  EXPECT_DOUBLE_EQ(hit.distance, 1e6 - 4.0);
  // So far that the entry point is lost to rounding: any answer, but an answer.
  cast_ray(map, Vec3(1e300, 1.5, 1.5), Vec3(-1, 0, 0), kInfinity);
  cast_ray(map, Vec3(-1e300, -1e300, 1.5), Vec3(1, 1, 0), kInfinity);
}

TEST(CastRay, EmptyGridNeverHits) {
  const VoxelMap map;
  EXPECT_FALSE(cast_ray(map, Vec3::Zero(), Vec3(1, 0, 0), 10.0).hit);
}

TEST(CastRay, RejectsBadRays) {
  const VoxelMap map(GridGeometry{Vec3::Zero(), 1.0, Index3(2, 2, 2)});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(cast_ray(map, Vec3::Zero(), Vec3::Zero(), 1.0), std::invalid_argument);
  EXPECT_THROW(cast_ray(map, Vec3::Zero(), Vec3(nan, 1, 0), 1.0), std::invalid_argument);
  EXPECT_THROW(cast_ray(map, Vec3(nan, 0, 0), Vec3(1, 0, 0), 1.0), std::invalid_argument);
  EXPECT_THROW(cast_ray(map, Vec3::Zero(), Vec3(1, 0, 0), -1.0), std::invalid_argument);
  EXPECT_THROW(cast_ray(map, Vec3::Zero(), Vec3(1, 0, 0), nan), std::invalid_argument);
}

TEST(LineOfSight, MatchesExactEnumerationAndIsSymmetric) {
  const GridGeometry grid{Vec3(-0.3, 0.2, 0.1), 0.2, Index3(12, 10, 9)};
  Rng rng = make_rng(5);
  const VoxelMap map = test_support::random_map(grid, 0.05, 2, rng);
  std::uniform_real_distribution<double> unit(-0.2, 1.2);
  const Vec3 extent = grid.max_corner() - grid.origin;
  int clear = 0;
  for (int segment = 0; segment < 2000; ++segment) {
    const Vec3 from = grid.origin + extent.cwiseProduct(Vec3(unit(rng), unit(rng), unit(rng)));
    const Vec3 to = grid.origin + extent.cwiseProduct(Vec3(unit(rng), unit(rng), unit(rng)));
    SCOPED_TRACE(segment);
    const LineOfSight forward = line_of_sight(map, from, to);
    const LineOfSight slow = reference::line_of_sight(map, from, to);
    ASSERT_EQ(forward.clear, slow.clear);
    expect_same_hit(forward.blocker, slow.blocker);
    EXPECT_EQ(static_cast<bool>(forward), forward.clear);
    // End points off the voxel faces: the segment crosses the same voxels either way.
    EXPECT_EQ(line_of_sight(map, to, from).clear, forward.clear);
    clear += forward.clear ? 1 : 0;
  }
  EXPECT_GT(clear, 200);
  EXPECT_LT(clear, 1800);
}

TEST(LineOfSight, ReportsTheBlocker) {
  VoxelMap map(GridGeometry{Vec3::Zero(), 1.0, Index3(6, 3, 3)});
  const ObjectId column = map.add_object({"column", {}, false});
  map.set(Index3(3, 1, 1), column);
  const LineOfSight blocked = line_of_sight(map, Vec3(0.5, 1.5, 1.5), Vec3(5.5, 1.5, 1.5));
  EXPECT_FALSE(blocked);
  EXPECT_EQ(blocked.blocker.object, column);
  EXPECT_EQ(blocked.blocker.voxel, Index3(3, 1, 1));
  EXPECT_DOUBLE_EQ(blocked.blocker.distance, 2.5);
  EXPECT_TRUE(line_of_sight(map, Vec3(0.5, 1.5, 1.5), Vec3(2.9, 1.5, 1.5)));
  EXPECT_TRUE(line_of_sight(map, Vec3(0.5, 0.5, 1.5), Vec3(5.5, 0.5, 1.5)));
  // A target inside the obstacle is hidden by it.
  EXPECT_FALSE(line_of_sight(map, Vec3(0.5, 1.5, 1.5), Vec3(3.5, 1.5, 1.5)));
}

TEST(LineOfSight, PointSegmentIsBlockedOnlyInsideAnObstacle) {
  VoxelMap map(GridGeometry{Vec3::Zero(), 1.0, Index3(3, 3, 3)});
  const ObjectId box = map.add_object({"box", {}, false});
  map.set(Index3(1, 1, 1), box);
  EXPECT_TRUE(line_of_sight(map, Vec3(0.5, 0.5, 0.5), Vec3(0.5, 0.5, 0.5)));
  EXPECT_TRUE(line_of_sight(map, Vec3(-5.0, 0.5, 0.5), Vec3(-5.0, 0.5, 0.5)));
  const LineOfSight inside = line_of_sight(map, Vec3(1.5, 1.5, 1.5), Vec3(1.5, 1.5, 1.5));
  EXPECT_FALSE(inside);
  EXPECT_EQ(inside.blocker.object, box);
  EXPECT_EQ(inside.blocker.distance, 0.0);
}

}  // namespace
}  // namespace tava
