#include "tava/map/visibility_field.hpp"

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

void expect_matches_naive(const VoxelMap& map, const VisibilityConfig& config) {
  const ScalarField fast = compute_visibility_field(map, config);
  const ScalarField slow = reference::visibility_field(map, config);
  EXPECT_EQ(fast.geometry.dims, map.geometry().dims);
  ASSERT_EQ(fast.values.size(), slow.values.size());
  for (std::size_t index = 0; index < fast.values.size(); ++index) {
    ASSERT_NEAR(fast.values[index], slow.values[index], 1e-4)
        << "voxel " << map.geometry().voxel_of_index(index).transpose();
  }
}

TEST(SphereDirections, AreUnitVectorsSpreadEvenly) {
  for (const int count : {1, 2, 7, 64, 500}) {
    SCOPED_TRACE(count);
    const std::vector<Vec3> directions = sphere_directions(count);
    ASSERT_EQ(directions.size(), static_cast<std::size_t>(count));
    Vec3 sum = Vec3::Zero();
    int upper = 0;
    int towards_x = 0;
    for (const Vec3& direction : directions) {
      EXPECT_NEAR(direction.norm(), 1.0, 1e-12);
      sum += direction;
      upper += direction.z() > 0.0 ? 1 : 0;
      towards_x += direction.x() > 0.0 ? 1 : 0;
    }
    if (count >= 64) {
      EXPECT_LT(sum.norm() / count, 0.02);
      EXPECT_EQ(upper, count / 2);
      EXPECT_NEAR(towards_x, 0.5 * count, 0.05 * count);
    }
  }
  EXPECT_EQ(sphere_directions(64), sphere_directions(64));
}

TEST(SphereDirections, NeighboursAreAboutEquallyFarApart) {
  // On an even spread, no two directions crowd together: the nearest neighbour of each is at
  // least half the angle a regular tiling of 64 caps would give.
  const std::vector<Vec3> directions = sphere_directions(64);
  const double cap_angle = std::sqrt(4.0 * 3.14159265358979 / 64.0);
  for (std::size_t a = 0; a < directions.size(); ++a) {
    double nearest = 4.0;
    for (std::size_t b = 0; b < directions.size(); ++b) {
      if (a != b) {
        nearest =
            std::min(nearest, std::acos(std::clamp(directions[a].dot(directions[b]), -1.0, 1.0)));
      }
    }
    EXPECT_GT(nearest, 0.5 * cap_angle) << a;
    EXPECT_LT(nearest, 1.5 * cap_angle) << a;
  }
}

TEST(SphereDirections, RejectsAnEmptySet) {
  EXPECT_THROW(sphere_directions(0), std::invalid_argument);
}

TEST(VisibilityField, MatchesNaiveRayCastingOnRandomMaps) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    Rng rng = make_rng(seed);
    std::uniform_int_distribution<int> size(1, 11);
    const GridGeometry grid{Vec3(unit(rng), unit(rng), -unit(rng)), 0.05 + 0.2 * unit(rng),
                            Index3(size(rng), size(rng), size(rng))};
    const VoxelMap map = test_support::random_map(grid, 0.25 * unit(rng), 2, rng);
    VisibilityConfig config;
    config.ray_count = 1 + static_cast<int>(40 * unit(rng));
    // Ranges from below one voxel to beyond the grid's diagonal.
    config.max_range = 0.5 * (grid.max_corner() - grid.origin).norm() * 3.0 * unit(rng);
    config.threads = 1 + static_cast<int>(seed % 2);
    SCOPED_TRACE(testing::Message()
                 << "seed " << seed << ", dims " << grid.dims.transpose() << ", rays "
                 << config.ray_count << ", range " << config.max_range);
    expect_matches_naive(map, config);
  }
}

// Open space, where the distance field lets rays start further out, on a grid whose z-rows
// take one full and one partial bundle of rays.
TEST(VisibilityField, MatchesNaiveRayCastingInOpenSpace) {
  const GridGeometry grid{Vec3::Zero(), 0.1, Index3(20, 17, 41)};
  VoxelMap map(grid);
  const ObjectId box = map.add_object({"box", {}, false});
  const auto fill = [&](const Index3& lo, const Index3& hi) {
    for (int i = lo.x(); i < hi.x(); ++i) {
      for (int j = lo.y(); j < hi.y(); ++j) {
        for (int k = lo.z(); k < hi.z(); ++k) {
          map.set(Index3(i, j, k), box);
        }
      }
    }
  };
  fill({0, 0, 0}, {20, 17, 1});   // floor
  fill({3, 11, 1}, {6, 16, 22});  // shelf
  fill({15, 4, 30}, {16, 5, 31});
  fill({9, 9, 40}, {10, 10, 41});
  expect_matches_naive(map, {.ray_count = 16, .max_range = 2.0, .threads = 0});
  expect_matches_naive(map, {.ray_count = 9, .max_range = 10.0, .threads = 0});
}

// Grids longer than 65,534 voxels in all (beyond the bundles' 16-bit step counts) take the
// plain ray-by-ray path.
TEST(VisibilityField, MatchesNaiveRayCastingOnAVeryLongGrid) {
  const GridGeometry grid{Vec3::Zero(), 0.1, Index3(1, 2, 65540)};
  Rng rng = make_rng(4);
  const VoxelMap map = test_support::random_map(grid, 0.01, 1, rng);
  expect_matches_naive(map, {.ray_count = 3, .max_range = 1.0, .threads = 0});
}

TEST(VisibilityField, EmptyMapSeesTheFullRangeEverywhere) {
  VoxelMap map(GridGeometry{Vec3::Zero(), 0.1, Index3(6, 5, 4)});
  for (const float value :
       compute_visibility_field(map, {.ray_count = 32, .max_range = 3.0}).values) {
    EXPECT_FLOAT_EQ(value, 3.0f);
  }
}

TEST(VisibilityField, OccupiedVoxelsAreZeroAndAnEnclosedVoxelSeesItsWalls) {
  const GridGeometry grid{Vec3::Zero(), 0.5, Index3(5, 5, 5)};
  VoxelMap map(grid);
  const ObjectId shell = map.add_object({"shell", {}, false});
  for (std::size_t index = 0; index < grid.voxel_count(); ++index) {
    const Index3 voxel = grid.voxel_of_index(index);
    if ((voxel.array() >= 1).all() && (voxel.array() <= 3).all() && voxel != Index3(2, 2, 2)) {
      map.set(index, shell);
    }
  }
  const ScalarField field = compute_visibility_field(map, {.ray_count = 64, .max_range = 10.0});
  for (std::size_t index = 0; index < grid.voxel_count(); ++index) {
    if (map.occupied(index)) {
      EXPECT_EQ(field.values[index], 0.0f);
    }
  }
  // From the centre of the hollow voxel, every ray meets the shell after 0.5 to 0.87 voxels.
  const float inside = field.at(Index3(2, 2, 2));
  EXPECT_GE(inside, 0.5f * 0.5f);
  EXPECT_LE(inside, 0.5f * 0.87f);
  // Outside the shell, at the corner, half of the sphere looks out of the grid.
  EXPECT_GT(field.at(Index3(0, 0, 0)), 5.0f);
}

TEST(VisibilityField, ZeroRangeGivesZeroAndZeroSizedGridGivesNothing) {
  Rng rng = make_rng(1);
  const VoxelMap map =
      test_support::random_map(GridGeometry{Vec3::Zero(), 0.1, Index3(4, 4, 4)}, 0.2, 1, rng);
  for (const float value :
       compute_visibility_field(map, {.ray_count = 8, .max_range = 0.0}).values) {
    EXPECT_EQ(value, 0.0f);
  }
  EXPECT_TRUE(compute_visibility_field(VoxelMap()).values.empty());
}

TEST(VisibilityField, ThreadCountDoesNotChangeTheResult) {
  Rng rng = make_rng(9);
  const VoxelMap map =
      test_support::random_map(GridGeometry{Vec3::Zero(), 0.1, Index3(14, 9, 11)}, 0.05, 1, rng);
  const ScalarField serial = compute_visibility_field(map, {.ray_count = 20, .threads = 1});
  EXPECT_EQ(compute_visibility_field(map, {.ray_count = 20, .threads = 2}).values, serial.values);
  EXPECT_EQ(compute_visibility_field(map, {.ray_count = 20, .threads = 0}).values, serial.values);
}

TEST(VisibilityField, RejectsBadConfigurations) {
  const VoxelMap map(GridGeometry{Vec3::Zero(), 0.1, Index3(2, 2, 2)});
  EXPECT_THROW(compute_visibility_field(map, {.ray_count = 0}), std::invalid_argument);
  EXPECT_THROW(compute_visibility_field(map, {.max_range = -1.0}), std::invalid_argument);
  EXPECT_THROW(
      compute_visibility_field(map, {.max_range = std::numeric_limits<double>::infinity()}),
      std::invalid_argument);
  EXPECT_THROW(compute_visibility_field(map, {.threads = -2}), std::invalid_argument);
}

}  // namespace
}  // namespace tava
