#include "tava/map/distance_field.hpp"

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

constexpr float kInfinity = std::numeric_limits<float>::infinity();

std::size_t count_of(const Index3& dims) {
  return static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y()) *
         static_cast<std::size_t>(dims.z());
}

// Squared distances are whole numbers, so the fast transform must match brute force exactly.
void expect_matches_brute_force(const std::vector<std::uint8_t>& occupancy, const Index3& dims,
                                const DistanceFieldConfig& config = {}) {
  const std::vector<float> fast = squared_distance_transform(occupancy, dims, config);
  const std::vector<float> slow = reference::squared_distance_transform(occupancy, dims);
  ASSERT_EQ(fast.size(), slow.size());
  for (std::size_t index = 0; index < fast.size(); ++index) {
    ASSERT_EQ(fast[index], slow[index])
        << "voxel " << index << " of a " << dims.transpose() << " grid";
  }
}

TEST(SquaredDistanceTransform, MatchesBruteForceOnRandomSmallGrids) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Rng rng = make_rng(seed);
    std::uniform_int_distribution<int> size(1, 12);
    const Index3 dims(size(rng), size(rng), size(rng));
    // Every tenth grid is empty; the rest range up to 30 % obstacles.
    const double density = seed % 10 == 0 ? 0.0 : std::uniform_real_distribution(0.0, 0.3)(rng);
    SCOPED_TRACE(testing::Message() << "seed " << seed << ", density " << density);
    expect_matches_brute_force(test_support::random_occupancy(dims, density, rng), dims);
  }
}

TEST(SquaredDistanceTransform, MatchesBruteForceOnLinesAndFlatGrids) {
  const std::vector<Index3> shapes = {{1, 1, 1},  {1, 1, 12}, {1, 12, 1}, {12, 1, 1},
                                      {1, 7, 11}, {9, 1, 5},  {12, 3, 1}, {2, 12, 2}};
  std::uint64_t seed = 100;
  for (const Index3& dims : shapes) {
    for (const double density : {0.05, 0.2}) {
      Rng rng = make_rng(seed++);
      SCOPED_TRACE(testing::Message() << "dims " << dims.transpose() << ", density " << density);
      expect_matches_brute_force(test_support::random_occupancy(dims, density, rng), dims);
    }
  }
}

// Slabs wider than one sweep chunk and tiles cut short at the end of a row.
TEST(SquaredDistanceTransform, MatchesBruteForceAcrossChunkAndTileEdges) {
  const std::vector<Index3> shapes = {{5, 50, 47}, {3, 17, 33}, {20, 4, 18}};
  std::uint64_t seed = 200;
  for (const Index3& dims : shapes) {
    Rng rng = make_rng(seed++);
    SCOPED_TRACE(testing::Message() << "dims " << dims.transpose());
    expect_matches_brute_force(test_support::random_occupancy(dims, 0.01, rng), dims);
  }
}

TEST(SquaredDistanceTransform, SingleObstacleGivesSquaredOffsets) {
  const Index3 dims(5, 6, 7);
  const GridGeometry grid{Vec3::Zero(), 1.0, dims};
  std::vector<std::uint8_t> occupancy(count_of(dims), 0);
  const Index3 obstacle(1, 4, 2);
  occupancy[grid.index(obstacle)] = 1;
  const std::vector<float> squared = squared_distance_transform(occupancy, dims);
  EXPECT_EQ(squared[grid.index(obstacle)], 0.0f);
  EXPECT_EQ(squared[grid.index(0, 0, 0)], 1.0f + 16.0f + 4.0f);
  EXPECT_EQ(squared[grid.index(4, 5, 6)], 9.0f + 1.0f + 16.0f);
  EXPECT_EQ(squared[grid.index(1, 4, 3)], 1.0f);
}

TEST(SquaredDistanceTransform, EmptyGridIsInfiniteEverywhere) {
  const Index3 dims(4, 3, 5);
  const std::vector<float> squared =
      squared_distance_transform(std::vector<std::uint8_t>(count_of(dims), 0), dims);
  for (const float value : squared) {
    EXPECT_EQ(value, kInfinity);
  }
}

TEST(SquaredDistanceTransform, FullGridIsZeroEverywhere) {
  const Index3 dims(4, 3, 5);
  const std::vector<float> squared =
      squared_distance_transform(std::vector<std::uint8_t>(count_of(dims), 1), dims);
  for (const float value : squared) {
    EXPECT_EQ(value, 0.0f);
  }
}

TEST(SquaredDistanceTransform, ZeroSizedGridGivesNothing) {
  EXPECT_TRUE(squared_distance_transform({}, Index3(0, 4, 4)).empty());
}

TEST(SquaredDistanceTransform, ThreadCountDoesNotChangeTheResult) {
  const Index3 dims(41, 29, 37);  // large enough to run in parallel
  Rng rng = make_rng(7);
  const std::vector<std::uint8_t> occupancy = test_support::random_occupancy(dims, 0.02, rng);
  const std::vector<float> serial = squared_distance_transform(occupancy, dims, {.threads = 1});
  EXPECT_EQ(squared_distance_transform(occupancy, dims, {.threads = 0}), serial);
  EXPECT_EQ(squared_distance_transform(occupancy, dims, {.threads = 2}), serial);
  EXPECT_EQ(squared_distance_transform(occupancy, dims, {.threads = 3}), serial);
}

TEST(SquaredDistanceTransform, RejectsBadArguments) {
  EXPECT_THROW(squared_distance_transform(std::vector<std::uint8_t>(5, 0), Index3(2, 2, 2)),
               std::invalid_argument);
  EXPECT_THROW(squared_distance_transform({}, Index3(-1, 2, 2)), std::invalid_argument);
  EXPECT_THROW(
      squared_distance_transform(std::vector<std::uint8_t>(8, 0), Index3(2, 2, 2), {.threads = -1}),
      std::invalid_argument);
}

TEST(ComputeDistanceField, ConvertsToMetresWithZeroInsideObstacles) {
  GridGeometry grid;
  grid.origin = Vec3(-1.0, 2.0, 0.5);
  grid.resolution = 0.25;
  grid.dims = Index3(6, 5, 4);
  VoxelMap map(grid);
  const ObjectId wall = map.add_object({"wall", {200, 200, 200}, false});
  map.set(Index3(2, 1, 3), wall);
  map.set(Index3(5, 4, 0), wall);

  const ScalarField field = compute_distance_field(map);
  EXPECT_EQ(field.geometry.dims, grid.dims);
  EXPECT_EQ(field.geometry.origin, grid.origin);
  ASSERT_EQ(field.values.size(), grid.voxel_count());
  for (std::size_t index = 0; index < grid.voxel_count(); ++index) {
    const Vec3 centre = grid.center(grid.voxel_of_index(index));
    const double nearest = std::min((centre - grid.center(Index3(2, 1, 3))).norm(),
                                    (centre - grid.center(Index3(5, 4, 0))).norm());
    EXPECT_NEAR(field.values[index], nearest, 1e-6) << "voxel " << index;
  }
  EXPECT_EQ(field.at(Index3(2, 1, 3)), 0.0f);
  EXPECT_FLOAT_EQ(field.at(Index3(2, 1, 2)), 0.25f);
}

TEST(ComputeDistanceField, MapWithoutObstaclesIsInfinite) {
  VoxelMap map(GridGeometry{Vec3::Zero(), 0.1, Index3(3, 4, 5)});
  for (const float value : compute_distance_field(map).values) {
    EXPECT_EQ(value, kInfinity);
  }
}

}  // namespace
}  // namespace tava
