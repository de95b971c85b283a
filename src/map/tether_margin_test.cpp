#include "tava/map/tether_margin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "map/map_test_support.hpp"

namespace tava {
namespace {

// The slow reference: each free voxel against every voxel of the map, in C order, with the
// cube-to-cube distance computed from the cubes' corners.
VoxelMap reference_margin(const VoxelMap& map, double margin) {
  VoxelMap grown = map;
  const GridGeometry& grid = map.geometry();
  for (std::size_t free = 0; free < grid.voxel_count(); ++free) {
    if (map.occupied(free)) {
      continue;
    }
    const Vec3 free_low =
        grid.center(grid.voxel_of_index(free)) - Vec3::Constant(0.5 * grid.resolution);
    for (std::size_t other = 0; other < grid.voxel_count(); ++other) {
      const ObjectId object = map.object_at(other);
      if (object == kFreeSpace || map.object(object).tether_contact_allowed) {
        continue;
      }
      const Vec3 low =
          grid.center(grid.voxel_of_index(other)) - Vec3::Constant(0.5 * grid.resolution);
      double squared = 0.0;
      for (int axis = 0; axis < 3; ++axis) {
        const double gap = std::max({0.0, low[axis] - (free_low[axis] + grid.resolution),
                                     free_low[axis] - (low[axis] + grid.resolution)});
        squared += gap * gap;
      }
      if (std::sqrt(squared) < margin - 1e-12) {
        grown.set(free, object);
        break;
      }
    }
  }
  return grown;
}

TEST(TetherMargin, MatchesTheReferenceOnRandomMaps) {
  Rng rng = make_rng(41);
  for (int trial = 0; trial < 12; ++trial) {
    const GridGeometry grid{Vec3(0.5, -0.3, 0.0), 0.1, Index3(9, 8, 7)};
    VoxelMap map = test_support::random_map(grid, 0.03, 3, rng);
    // One of the three objects allows contact: it is not grown.
    VoxelMap with_allowed(grid);
    for (int n = 1; n <= 3; ++n) {
      with_allowed.add_object({"object-" + std::to_string(n), {128, 128, 128}, n == 2});
    }
    for (std::size_t index = 0; index < grid.voxel_count(); ++index) {
      with_allowed.set(index, map.object_at(index));
    }
    for (const double margin : {0.05, 0.1, 0.15, 0.25}) {
      SCOPED_TRACE(testing::Message() << "trial " << trial << ", margin " << margin);
      const VoxelMap fast = with_tether_margin(with_allowed, margin);
      const VoxelMap slow = reference_margin(with_allowed, margin);
      ASSERT_EQ(fast.voxels(), slow.voxels());
    }
  }
}

TEST(TetherMargin, GrowsForbiddenObjectsOnlyAndKeepsTheRest) {
  const GridGeometry grid{Vec3::Zero(), 0.1, Index3(9, 9, 9)};
  VoxelMap map(grid);
  const ObjectId forbidden = map.add_object({"desk", {0, 0, 0}, false});
  const ObjectId allowed = map.add_object({"column", {0, 0, 0}, true});
  map.set(Index3(2, 4, 4), forbidden);
  map.set(Index3(6, 4, 4), allowed);
  const VoxelMap grown = with_tether_margin(map, 0.1);
  // The 26 neighbours of the desk's voxel, and nothing beyond them.
  EXPECT_EQ(grown.object_at(Index3(1, 3, 5)), forbidden);
  EXPECT_EQ(grown.object_at(Index3(3, 4, 4)), forbidden);
  EXPECT_EQ(grown.object_at(Index3(4, 4, 4)), kFreeSpace);
  EXPECT_EQ(grown.object_at(Index3(0, 4, 4)), kFreeSpace);
  EXPECT_EQ(grown.occupied_count(), 27U + 1U);
  // The column allows contact: unchanged.
  EXPECT_EQ(grown.object_at(Index3(5, 4, 4)), kFreeSpace);
  EXPECT_EQ(grown.object_at(Index3(6, 4, 4)), allowed);
  // The reel's voxel stays free, however near.
  const Vec3 reel = grid.center(Index3(3, 4, 4));
  const VoxelMap around_reel = with_tether_margin(map, 0.1, {reel});
  EXPECT_EQ(around_reel.object_at(Index3(3, 4, 4)), kFreeSpace);
  EXPECT_EQ(around_reel.object_at(Index3(3, 4, 5)), forbidden);
  // No margin: the same map; a bad one: an error.
  EXPECT_EQ(with_tether_margin(map, 0.0).voxels(), map.voxels());
  EXPECT_THROW(with_tether_margin(map, -0.1), std::invalid_argument);
  EXPECT_THROW(with_tether_margin(map, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
}

}  // namespace
}  // namespace tava
