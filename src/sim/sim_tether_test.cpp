#include "sim/sim_tether.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tava/core/random.hpp"
#include "tava/map/primitives.hpp"

namespace tava::sim_detail {
namespace {

// A 4 x 4 x 3 m grid at 0.1 m with one box whose faces lie on voxel faces.
struct BoxWorld {
  VoxelMap map;
  Vec3 low;
  Vec3 high;
  ObjectId id = kFreeSpace;
};

BoxWorld box_world(const Vec3& low, const Vec3& high) {
  BoxWorld world;
  world.map = VoxelMap(make_grid_geometry(Vec3(0.0, 0.0, 0.0), Vec3(4.0, 4.0, 3.0), 0.1));
  world.id = world.map.add_object({"box", {200, 100, 50}, true});
  rasterize(BoxPrimitive{0.5 * (low + high), high - low, 0.0}, world.id, world.map);
  world.low = low;
  world.high = high;
  return world;
}

double distance_to_box(const Vec3& point, const Vec3& low, const Vec3& high) {
  return (point - point.cwiseMax(low).cwiseMin(high)).norm();
}

TEST(SightFromAnchor, LeavesOutOnlyTheAnchorsNeighbourhood) {
  const BoxWorld world = box_world({1.0, 1.0, 0.0}, {2.0, 2.0, 3.0});
  // An anchor 3 mm off the box's -x face: a segment into the box is blocked beyond the
  // clearance, one leaving the box is clear.
  const Vec3 anchor(0.997, 1.5, 1.0);
  EXPECT_FALSE(sight_from_anchor(world.map, anchor, {1.5, 1.5, 1.0}, 0.01).clear);
  EXPECT_TRUE(sight_from_anchor(world.map, anchor, {0.2, 1.5, 1.0}, 0.01).clear);
  // Into the box but ending within the clearance: nothing is tested.
  EXPECT_TRUE(sight_from_anchor(world.map, anchor, {1.005, 1.5, 1.0}, 0.01).clear);
  EXPECT_FALSE(sight_from_anchor(world.map, anchor, {1.005, 1.5, 1.0}, 0.0).clear);
  // A point exactly on the box's min face is inside its first voxel.
  EXPECT_FALSE(line_of_sight(world.map, {0.5, 1.5, 1.0}, {1.0, 1.5, 1.0}).clear);
}

TEST(FindWrap, WrapsAVerticalEdgeAtTheCorner) {
  const BoxWorld world = box_world({1.0, 1.0, 0.0}, {1.4, 1.4, 3.0});
  const Vec3 anchor(0.2, 1.2, 0.5);
  // The UAV moves from beyond the box's +y side to behind it.
  const Vec3 clear_end(3.0, 2.0, 1.5);
  const Vec3 blocked_end(3.0, 1.75, 1.5);  // behind the corner, beside the box's far side
  ASSERT_TRUE(sight_from_anchor(world.map, anchor, clear_end, 0.01).clear);
  ASSERT_FALSE(sight_from_anchor(world.map, anchor, blocked_end, 0.01).clear);
  const TetherGeometryConfig config;
  const std::optional<Wrap> wrap = find_wrap(world.map, anchor, clear_end, blocked_end, config);
  ASSERT_TRUE(wrap.has_value());
  EXPECT_EQ(wrap->object, world.id);
  // Seen from the anchor, (1.0, 1.4) lies at atan(0.2/0.8) = 14.0 deg, (1.4, 1.4) at
  // atan(0.2/1.2) = 9.5 deg: sweeping down from above, the tether meets (1.0, 1.4).
  const double diagonal = config.contact_offset / std::sqrt(2.0);
  EXPECT_NEAR(wrap->contact.x(), 1.0 - diagonal, 1e-6);
  EXPECT_NEAR(wrap->contact.y(), 1.4 + diagonal, 1e-6);
  EXPECT_GT(wrap->contact.z(), anchor.z());
  EXPECT_LT(wrap->contact.z(), clear_end.z());
  EXPECT_EQ(wrap->edge_axis, 2);
  EXPECT_NEAR(wrap->edge_low, 0.0, 1e-9);
  EXPECT_NEAR(wrap->edge_high, 3.0, 1e-9);
  // Grazing: the UAV position lies on the line from the anchor through the corner.
  const Vec3 corner(1.0, 1.4, wrap->contact.z());
  const Vec3 grazing_direction = (wrap->grazing_end - anchor).normalized();
  const Vec3 corner_direction = corner - anchor;
  EXPECT_LT((corner_direction - corner_direction.dot(grazing_direction) * grazing_direction)
                .head<2>()
                .norm(),
            1e-6);
  EXPECT_GT(bend_side(anchor, wrap->contact, blocked_end, wrap->bend), 0.0);
  EXPECT_LT(bend_side(anchor, wrap->contact, clear_end, wrap->bend), 0.0);
  EXPECT_TRUE(sight_from_anchor(world.map, wrap->contact, wrap->grazing_end, 0.01).clear);
  EXPECT_TRUE(sight_from_anchor(world.map, wrap->contact, blocked_end, 0.01).clear);
}

TEST(FindWrap, WrapsAHorizontalEdgeOverAWall) {
  // A low wall across y; the UAV drops from above it to behind it.
  const BoxWorld world = box_world({1.5, 0.5, 0.0}, {1.7, 3.5, 1.0});
  const Vec3 anchor(0.5, 2.0, 0.3);
  const std::optional<Wrap> wrap =
      find_wrap(world.map, anchor, {3.0, 2.1, 2.5}, {3.0, 2.1, 0.5}, TetherGeometryConfig{});
  ASSERT_TRUE(wrap.has_value());
  EXPECT_EQ(wrap->edge_axis, 1);  // along y
  EXPECT_NEAR(wrap->edge_low, 0.5, 1e-9);
  EXPECT_NEAR(wrap->edge_high, 3.5, 1e-9);
  EXPECT_NEAR(wrap->contact.x(), 1.5 - 0.003 / std::sqrt(2.0), 1e-6);  // the wall's near top edge
  EXPECT_NEAR(wrap->contact.z(), 1.0 + 0.003 / std::sqrt(2.0), 1e-6);
}

// Invariants on random boxes and sweeps: the contact is free, near the box's surface (a nudge
// away), the anchor sees it, it sees the grazing position and the blocked end, and the bend
// is positive on the blocked side.
TEST(FindWrap, InvariantsOnRandomSweeps) {
  Rng rng = make_rng(31);
  std::uniform_real_distribution<double> corner(1.2, 2.4);
  std::uniform_int_distribution<int> size(2, 8);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const TetherGeometryConfig config;
  int wraps = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 low(std::round(corner(rng) * 10) / 10, std::round(corner(rng) * 10) / 10, 0.0);
    const Vec3 high = low + Vec3(size(rng), size(rng), size(rng) + 10) * 0.1;
    const BoxWorld world = box_world(low, high);
    const Vec3 anchor(0.1 + unit(rng), 0.1 + 3.8 * unit(rng), 0.1 + unit(rng));
    const Vec3 from(3.95 - 0.3 * unit(rng), 3.8 * unit(rng) + 0.1, 2.9 * unit(rng));
    const Vec3 to(3.95 - 0.3 * unit(rng), 3.8 * unit(rng) + 0.1, 2.9 * unit(rng));
    if (!sight_from_anchor(world.map, anchor, from, config.anchor_clearance) ||
        sight_from_anchor(world.map, anchor, to, config.anchor_clearance)) {
      continue;
    }
    SCOPED_TRACE(testing::Message() << "trial " << trial);
    const std::optional<Wrap> wrap = find_wrap(world.map, anchor, from, to, config);
    ASSERT_TRUE(wrap.has_value());
    ++wraps;
    const auto voxel = world.map.geometry().voxel_containing(wrap->contact);
    EXPECT_TRUE(!voxel || !world.map.occupied(*voxel));
    const double gap = distance_to_box(wrap->contact, low, high);
    EXPECT_GT(gap, 0.5 * config.contact_offset);
    EXPECT_LT(gap, 8.0 * config.contact_offset + 1e-9);
    EXPECT_TRUE(sight_from_anchor(world.map, anchor, wrap->contact, config.anchor_clearance));
    EXPECT_TRUE(sight_from_anchor(world.map, wrap->contact, wrap->grazing_end, 1e-6));
    EXPECT_GT(bend_side(anchor, wrap->contact, to, wrap->bend), 0.0);
    EXPECT_LT(bend_side(anchor, wrap->contact, from, wrap->bend), 0.0);
  }
  EXPECT_GT(wraps, 50);
}

// Reference: the shortest path over a dense scan of the line.
TEST(ShortestAlongAxis, MatchesADenseScan) {
  Rng rng = make_rng(8);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3 below(coordinate(rng), coordinate(rng), coordinate(rng));
    const Vec3 contact(coordinate(rng), coordinate(rng), coordinate(rng));
    const Vec3 above(coordinate(rng), coordinate(rng), coordinate(rng));
    const int axis = trial % 3;
    const auto length = [&](double along) {
      Vec3 point = contact;
      point[axis] = along;
      return (point - below).norm() + (above - point).norm();
    };
    double best = 0.0;
    double best_length = 1e300;
    for (double along = -6.0; along <= 6.0; along += 2e-4) {
      if (length(along) < best_length) {
        best_length = length(along);
        best = along;
      }
    }
    const double fast = shortest_along_axis(below, contact, above, axis);
    EXPECT_LE(length(fast), best_length + 1e-9);
    EXPECT_NEAR(fast, best, 2e-3);
  }
}

}  // namespace
}  // namespace tava::sim_detail
