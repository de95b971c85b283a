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
VoxelMap reference_margin(const VoxelMap& map, double margin, GrownObjects which) {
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
      if (object == kFreeSpace || (which == GrownObjects::kForbiddingContact &&
                                   map.object(object).tether_contact_allowed)) {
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
      for (const GrownObjects which : {GrownObjects::kForbiddingContact, GrownObjects::kAll}) {
        SCOPED_TRACE(testing::Message() << "trial " << trial << ", margin " << margin
                                        << (which == GrownObjects::kAll ? ", all" : ""));
        const VoxelMap fast = with_tether_margin(with_allowed, margin, {}, which);
        const VoxelMap slow = reference_margin(with_allowed, margin, which);
        ASSERT_EQ(fast.voxels(), slow.voxels());
      }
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

// The clearance test on tether segments: what forbids contact counts within the margin, what
// allows it does not, and the first margin (plus a voxel's diagonal) from an anchor is free.
TEST(TetherClearance, RejectsSegmentsNearForbiddenObjectsOnly) {
  const GridGeometry grid{Vec3::Zero(), 0.1, Index3(40, 20, 20)};
  VoxelMap map(grid);
  const ObjectId desk = map.add_object({"desk", {0, 0, 0}, false});
  const ObjectId column = map.add_object({"column", {0, 0, 0}, true});
  for (int i = 18; i < 22; ++i) map.set(Index3(i, 10, 5), desk);  // x 1.8-2.2, y 1.0-1.1
  for (int k = 0; k < 20; ++k) map.set(Index3(30, 10, k), column);
  const TetherClearance clearance(map, 0.2);
  EXPECT_DOUBLE_EQ(clearance.anchor_skip(), 0.2 + std::sqrt(3.0) * 0.1);
  // Passing 0.15 m beside the desk (y 1.25, the desk's face at 1.1): too close.
  EXPECT_EQ(clearance.violated_by(Vec3(0.5, 1.25, 0.55), Vec3(3.5, 1.25, 0.55)), desk);
  // 0.35 m beside it: clear.
  EXPECT_EQ(clearance.violated_by(Vec3(0.5, 1.45, 0.55), Vec3(3.5, 1.45, 0.55)), kFreeSpace);
  // Beside the column, which allows contact, at any distance: clear.
  EXPECT_EQ(clearance.violated_by(Vec3(3.05, 0.2, 0.55), Vec3(3.05, 1.9, 0.55)), kFreeSpace);
  // An anchor beside the desk: the first anchor_skip() metres are not checked ...
  const Vec3 anchor(2.0, 1.2, 0.55);
  EXPECT_EQ(clearance.violated_by(anchor, Vec3(2.0, 1.9, 0.55)), kFreeSpace);
  // ... but a far end beside it is, unless it is an anchor too.
  EXPECT_EQ(clearance.violated_by(Vec3(2.0, 1.9, 0.55), anchor), desk);
  EXPECT_EQ(clearance.violated_by(Vec3(2.0, 1.9, 0.55), anchor, true), kFreeSpace);
  // No margin: nothing is rejected.
  EXPECT_EQ(TetherClearance(map, 0.0).violated_by(Vec3(0.5, 1.15, 0.55), Vec3(3.5, 1.15, 0.55)),
            kFreeSpace);
  EXPECT_EQ(TetherClearance().violated_by(Vec3(0.5, 1.15, 0.55), Vec3(3.5, 1.15, 0.55)),
            kFreeSpace);
}

}  // namespace
}  // namespace tava
