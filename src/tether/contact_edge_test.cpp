#include "tava/tether/contact_edge.hpp"

#include <gtest/gtest.h>

namespace tava {
namespace {

// A 0.5 x 0.5 x 1.5 m box on a 0.1 m grid, voxels [5, 10) x [5, 10) x [0, 15).
struct BoxMap {
  VoxelMap map{GridGeometry{Vec3::Zero(), 0.1, Index3(20, 20, 20)}};
  ObjectId box = map.add_object({"box", {1, 2, 3}, true});
  BoxMap() {
    for (int i = 5; i < 10; ++i) {
      for (int j = 5; j < 10; ++j) {
        for (int k = 0; k < 15; ++k) map.set(Index3(i, j, k), box);
      }
    }
  }
};

TEST(ContactEdge, AContactBesideAVerticalEdgeSlidesAlongTheWholeEdge) {
  const BoxMap world;
  const ContactPoint contact{Vec3(0.498, 0.498, 0.73), world.box};
  const std::optional<ContactEdge> edge = contact_edge_in(world.map, contact);
  ASSERT_TRUE(edge.has_value());
  EXPECT_TRUE(edge->low.isApprox(Vec3(0.498, 0.498, 0.0)));
  EXPECT_TRUE(edge->high.isApprox(Vec3(0.498, 0.498, 1.5)));
  // The far top edge runs along x.
  const std::optional<ContactEdge> top =
      contact_edge_in(world.map, ContactPoint{Vec3(0.77, 1.002, 1.502), world.box});
  ASSERT_TRUE(top.has_value());
  EXPECT_TRUE(top->low.isApprox(Vec3(0.5, 1.002, 1.502)));
  EXPECT_TRUE(top->high.isApprox(Vec3(1.0, 1.002, 1.502)));
}

TEST(ContactEdge, AnEdgeContactNearAPlaneAcrossTheEdgeStillSlides) {
  // A vertical edge crosses a horizontal voxel plane every 0.1 m: a contact that happens to lie
  // within the face tolerance of one (0.73 and 0.695 below: 5 mm either side of 0.7) is near
  // three planes, yet on the edge, for the box goes on above and below it.
  const BoxMap world;
  for (const double z : {0.695, 0.705, 1.495, 0.005}) {
    const std::optional<ContactEdge> edge =
        contact_edge_in(world.map, ContactPoint{Vec3(0.498, 0.498, z), world.box});
    ASSERT_TRUE(edge.has_value()) << z;
    EXPECT_TRUE(edge->low.isApprox(Vec3(0.498, 0.498, 0.0))) << z;
    EXPECT_TRUE(edge->high.isApprox(Vec3(0.498, 0.498, 1.5))) << z;
  }
  // The same along a horizontal edge of the top, near a vertical plane across it.
  const std::optional<ContactEdge> top =
      contact_edge_in(world.map, ContactPoint{Vec3(0.804, 1.002, 1.502), world.box});
  ASSERT_TRUE(top.has_value());
  EXPECT_TRUE(top->low.isApprox(Vec3(0.5, 1.002, 1.502)));
  EXPECT_TRUE(top->high.isApprox(Vec3(1.0, 1.002, 1.502)));
}

TEST(ContactEdge, FacesCornersAndOtherObjectsHaveNoEdge) {
  const BoxMap world;
  EXPECT_FALSE(contact_edge_in(world.map, {Vec3(0.498, 0.73, 0.73), world.box}));    // a face
  EXPECT_FALSE(contact_edge_in(world.map, {Vec3(0.498, 0.498, 1.502), world.box}));  // a corner
  EXPECT_FALSE(contact_edge_in(world.map, {Vec3(0.498, 0.498, 0.73), kFreeSpace}));  // not it
  EXPECT_FALSE(contact_edge_in(world.map, {Vec3(1.3, 1.3, 0.73), world.box}));       // in air
  // Corners at the bottom (the box stands on the grid's floor) and at the far top.
  EXPECT_FALSE(contact_edge_in(world.map, {Vec3(1.002, 1.002, 1.502), world.box}));
  EXPECT_FALSE(contact_edge_in(world.map, {Vec3(0.498, 1.002, 1.502), world.box}));
}

TEST(ContactEdge, ClearOfTheEndsOnlyAlongAnEdgeAwayFromItsEnds) {
  const BoxMap world;
  const auto clear = [&](const Vec3& point, double margin) {
    return clear_of_edge_ends(world.map, {point, world.box}, margin);
  };
  // The vertical edge runs 0 to 1.5 m; the top edge along x from 0.5 to 1.0 m.
  EXPECT_TRUE(clear(Vec3(0.498, 0.498, 0.73), 0.1));
  EXPECT_TRUE(clear(Vec3(0.498, 0.498, 1.39), 0.1));
  EXPECT_FALSE(clear(Vec3(0.498, 0.498, 1.41), 0.1));  // 9 cm below the top
  EXPECT_FALSE(clear(Vec3(0.498, 0.498, 0.05), 0.1));  // at the floor end too
  EXPECT_TRUE(clear(Vec3(0.75, 1.002, 1.502), 0.2));
  EXPECT_FALSE(clear(Vec3(0.95, 1.002, 1.502), 0.1));
  EXPECT_FALSE(clear(Vec3(0.498, 0.498, 1.502), 0.01));  // a corner has no edge
  EXPECT_FALSE(clear(Vec3(0.498, 0.73, 0.73), 0.01));    // nor has a face
  // Without a margin there is no rule.
  EXPECT_TRUE(clear(Vec3(0.498, 0.498, 1.502), 0.0));
  EXPECT_TRUE(clear(Vec3(0.95, 1.002, 1.502), 0.0));
}

TEST(ContactEdge, ATetherTurnsACornerFromAnEdgeOntoOneThatMeetsIt) {
  const BoxMap world;
  const ContactPoint vertical{Vec3(0.498, 0.498, 0.73), world.box};  // ends at (0.5, 0.5, 1.5)
  const auto corner = [&](const ContactPoint& below, const Vec3& point) {
    return wraps_round_corner(world.map, below, {point, world.box});
  };
  // Both top edges that leave the vertical edge's upper end, wherever along them.
  EXPECT_TRUE(corner(vertical, Vec3(0.75, 0.498, 1.502)));
  EXPECT_TRUE(corner(vertical, Vec3(0.498, 0.93, 1.502)));
  // Either order: the top edge below, the vertical edge above.
  EXPECT_TRUE(corner({Vec3(0.75, 0.498, 1.502), world.box}, vertical.point));
  // The far top edges and the other vertical edges meet it nowhere.
  EXPECT_FALSE(corner(vertical, Vec3(0.77, 1.002, 1.502)));
  EXPECT_FALSE(corner(vertical, Vec3(1.002, 0.93, 1.502)));
  EXPECT_FALSE(corner(vertical, Vec3(1.002, 0.498, 0.73)));
  // The same edge twice is no corner; nor is the reel below, another object, or no edge.
  EXPECT_FALSE(corner(vertical, Vec3(0.498, 0.498, 1.1)));
  EXPECT_FALSE(corner({Vec3(0.3, 0.3, 0.1), kFreeSpace}, Vec3(0.75, 0.498, 1.502)));
  EXPECT_FALSE(wraps_round_corner(world.map, {vertical.point, static_cast<ObjectId>(world.box + 1)},
                                  {Vec3(0.75, 0.498, 1.502), world.box}));
  EXPECT_FALSE(corner({Vec3(0.498, 0.73, 0.73), world.box}, Vec3(0.75, 0.498, 1.502)));
}

TEST(ContactEdge, APlaceableContactKeepsTheEndMarginNoCornerAndLevelRule) {
  const BoxMap world;
  const ContactPoint vertical{Vec3(0.498, 0.498, 0.73), world.box};
  const ContactPoint reel{Vec3(0.3, 0.3, 0.1), kFreeSpace};
  const ContactPoint top_near{Vec3(0.75, 0.498, 1.502), world.box};  // meets the vertical edge
  const ContactPoint top_far{Vec3(0.75, 1.002, 1.502), world.box};   // does not
  const ContactPlacementRule margin{0.1, true};
  EXPECT_TRUE(placeable(world.map, reel, top_near, margin));
  EXPECT_FALSE(placeable(world.map, vertical, top_near, margin));
  EXPECT_TRUE(placeable(world.map, vertical, top_far, margin));
  EXPECT_FALSE(placeable(world.map, reel, {Vec3(0.95, 1.002, 1.502), world.box}, margin));
  // Without a margin there is no end or corner rule.
  EXPECT_TRUE(placeable(world.map, vertical, top_near, {0.0, true}));
  // The level rule: the top edges are level, the vertical ones are not, with a margin or none.
  EXPECT_TRUE(on_level_edge(world.map, top_far));
  EXPECT_TRUE(on_level_edge(world.map, {Vec3(0.498, 0.93, 1.502), world.box}));
  EXPECT_FALSE(on_level_edge(world.map, vertical));
  EXPECT_FALSE(on_level_edge(world.map, {Vec3(0.498, 0.498, 1.502), world.box}));  // a corner
  for (const double end_margin : {0.0, 0.1}) {
    const ContactPlacementRule no_level{end_margin, false};
    EXPECT_FALSE(placeable(world.map, vertical, top_far, no_level)) << end_margin;
    EXPECT_FALSE(placeable(world.map, reel, top_near, no_level)) << end_margin;
    EXPECT_TRUE(placeable(world.map, reel, vertical, no_level)) << end_margin;
  }
}

}  // namespace
}  // namespace tava
