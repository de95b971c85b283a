#include "tava/tether/wander_contact.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "tava/core/random.hpp"
#include "tava/map/ray_cast.hpp"
#include "tava/scenario/scenario.hpp"
#include "tether/iros_column_test_support.hpp"
#include "tether/segment_test_support.hpp"

namespace tava {
namespace {

using test_support::iros_column;
using test_support::kShaftHigh;
using test_support::kShaftLow;

// A tether wrapped at the shaft's near corner runs along its -y face, 1 cm off it at the far
// corner: the wander wraps that far edge.
TEST(WanderContact, FindsTheFarEdgeOfTheFaceATetherRunsAlong) {
  const VoxelMap& map = iros_column().map;
  const Vec3 anchor(kShaftLow - 0.002, kShaftLow - 0.002, 1.0);
  const Vec3 end(2.6, kShaftLow - 0.025, 1.0);
  const std::optional<WanderContact> contact = wander_contact(map, anchor, end);
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(map.object(contact->object).name, "cardboard-shaft");
  EXPECT_NEAR(contact->point.x(), kShaftHigh, 0.01);
  EXPECT_NEAR(contact->point.y(), kShaftLow, 0.01);
  EXPECT_GT(contact->toward_wrap.y(), 0.5);  // toward the face
  // The line must rise about 0.8 cm at the far corner, 2.7 cm at the end.
  EXPECT_GT(contact->wander_needed, 0.01);
  EXPECT_LT(contact->wander_needed, 0.05);
}

TEST(WanderContact, NothingWhereTheSegmentKeepsClearOrIsBlocked) {
  const VoxelMap& map = iros_column().map;
  const Vec3 anchor(kShaftLow - 0.002, kShaftLow - 0.002, 1.0);
  // Leaving the corner 25 degrees off the face: 0.3 m from the far edge's line at 1.1 m.
  EXPECT_FALSE(wander_contact(map, anchor, Vec3(2.6, 0.97, 1.0)).has_value());
  // Blocked already: the plan's contact rule, not the wander, wraps the shaft there.
  EXPECT_FALSE(wander_contact(map, Vec3(0.33, 1.65, 1.0), Vec3(2.8, 1.65, 1.0)).has_value());
  // Open space from the reel.
  EXPECT_FALSE(wander_contact(map, Vec3(0.33, 1.65, 0.15), Vec3(1.0, 0.5, 1.2)).has_value());
  // Degenerate: the end at the anchor.
  EXPECT_FALSE(wander_contact(map, anchor, anchor).has_value());
}

// Against the definition, on random segments round the shaft: a contact found is where the
// line of sight is lost along its way (just short of wander_needed clear, just past blocked);
// where none is found, every way at the full radius is clear or ends inside an obstacle.
TEST(WanderContact, MatchesLineOfSightOnRandomSegments) {
  const VoxelMap& map = iros_column().map;
  const WanderContactConfig config;
  Rng random = make_rng(11);
  std::uniform_real_distribution<double> across(0.2, 3.1);
  std::uniform_real_distribution<double> height(0.3, 2.5);
  int found = 0;
  int none = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 anchor(across(random), across(random), height(random));
    const Vec3 end(across(random), across(random), height(random));
    if (!test_support::free_segment(map, anchor, end)) continue;
    const std::optional<WanderContact> contact = wander_contact(map, anchor, end, config);
    if (contact) {
      ++found;
      EXPECT_LE(contact->wander_needed, config.radius);
      EXPECT_TRUE(
          line_of_sight(map, anchor, end + (contact->wander_needed - 1e-3) * contact->toward_wrap)
              .clear);
      EXPECT_FALSE(
          line_of_sight(map, anchor, end + (contact->wander_needed + 1e-3) * contact->toward_wrap)
              .clear);
    } else {
      ++none;
      const Vec3 axis = (end - anchor).normalized();
      const Vec3 first = axis.unitOrthogonal();
      const Vec3 second = axis.cross(first);
      for (int way = 0; way < config.directions; ++way) {
        const double angle = 2.0 * std::numbers::pi * way / config.directions;
        const Vec3 moved =
            end + config.radius * (std::cos(angle) * first + std::sin(angle) * second);
        const std::optional<Index3> voxel = map.geometry().voxel_containing(moved);
        EXPECT_TRUE(!voxel || map.occupied(*voxel) || line_of_sight(map, anchor, moved).clear);
      }
    }
  }
  EXPECT_GT(found, 10);
  EXPECT_GT(none, 10);
}

TEST(WanderContact, LookupReadsEachWaypointsActiveAnchor) {
  const VoxelMap& map = iros_column().map;
  ContactStack stack(Vec3(0.33, 1.65, 0.15));
  stack.push(Vec3(kShaftLow - 0.002, kShaftLow - 0.002, 1.0), 1);
  const std::vector<PlannedWaypoint> path =
      waypoints_with_stack(stack, {Vec3(2.6, kShaftLow - 0.025, 1.0), Vec3(2.6, 0.97, 1.0)});
  const WanderContactLookup lookup = wander_contact_lookup(map);
  EXPECT_TRUE(lookup(path[0]).has_value());
  EXPECT_FALSE(lookup(path[1]).has_value());
}

}  // namespace
}  // namespace tava
