#include "tava/tether/wrap_margin.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "tava/core/random.hpp"
#include "tava/map/ray_cast.hpp"
#include "tava/scenario/scenario.hpp"
#include "tava/tether/wander_contact.hpp"
#include "tether/iros_column_test_support.hpp"
#include "tether/segment_test_support.hpp"

namespace tava {
namespace {

using test_support::iros_column;
using test_support::kShaftLow;

// A tether wrapped at the shaft's near corner runs along its -y face, 1 cm off it at the far
// corner: about 3 cm of UAV motion wraps that far edge.
const Vec3 kAnchor(kShaftLow - 0.002, kShaftLow - 0.002, 1.0);
const Vec3 kAlongTheFace(2.6, kShaftLow - 0.025, 1.0);

TEST(WrapMargin, AnEdgeWithinTheMarginBreaksItAndOneBeyondDoesNot) {
  const VoxelMap& map = iros_column().map;
  const WrapMargin rule(map, 0.1, 0.01);
  const std::optional<WanderContact> close = rule.violated_by(kAnchor, kAlongTheFace);
  ASSERT_TRUE(close.has_value());
  EXPECT_EQ(map.object(close->object).name, "cardboard-shaft");
  EXPECT_LT(close->wander_needed, 0.05);
  EXPECT_FALSE(WrapMargin(map, 0.01, 0.0).violated_by(kAnchor, kAlongTheFace).has_value());
  // Leaving the corner 25 degrees off the face: 0.3 m from the far edge's line.
  EXPECT_FALSE(rule.violated_by(kAnchor, Vec3(2.6, 0.97, 1.0)).has_value());
  // Approaching, only the approach margin applies.
  const WrapMargin approaching = rule.approaching();
  EXPECT_DOUBLE_EQ(approaching.applied(), 0.01);
  EXPECT_FALSE(approaching.violated_by(kAnchor, kAlongTheFace).has_value());
  EXPECT_TRUE(approaching.violated_within(kAnchor, kAlongTheFace, 0.1).has_value());
}

// The grown map only decides where the exact test runs: on random segments round the shaft,
// the answer is wander_contact's with the reach as its radius, found or not, the same edge.
TEST(WrapMargin, MatchesWanderContactOnRandomSegments) {
  const VoxelMap& map = iros_column().map;
  Rng random = make_rng(29);
  std::uniform_real_distribution<double> across(0.2, 3.1);
  std::uniform_real_distribution<double> height(0.3, 2.5);
  for (const double margin : {0.05, 0.1, 0.2}) {
    const WrapMargin rule(map, margin, 0.5 * margin);
    int broken = 0;
    int kept = 0;
    for (int trial = 0; trial < 1200; ++trial) {
      // Half the anchors on the shaft's corners, where planned contacts sit.
      const Vec3 anchor = trial % 2 == 0 ? Vec3(across(random), across(random), height(random))
                                         : Vec3(trial % 4 == 1 ? kShaftLow - 0.002 : 1.817,
                                                kShaftLow - 0.002, height(random));
      const Vec3 end(across(random), across(random), height(random));
      if (!test_support::free_segment(map, anchor, end)) continue;
      for (const double reach : {margin, 0.5 * margin}) {
        WanderContactConfig wander;
        wander.radius = reach;
        wander.min_anchor_distance = rule.anchor_skip();
        const std::optional<WanderContact> fast = rule.violated_within(anchor, end, reach);
        const std::optional<WanderContact> slow = wander_contact(map, anchor, end, wander);
        ASSERT_EQ(fast.has_value(), slow.has_value()) << "reach " << reach << ", trial " << trial;
        if (fast) {
          EXPECT_EQ(fast->point, slow->point);
          EXPECT_EQ(fast->wander_needed, slow->wander_needed);
        }
        if (reach == margin) ++(fast ? broken : kept);
      }
    }
    EXPECT_GT(broken, 10) << margin;
    EXPECT_GT(kept, 10) << margin;
  }
}

TEST(WrapMargin, NoMarginNoRuleAndBadMarginsAreRefused) {
  const VoxelMap& map = iros_column().map;
  EXPECT_FALSE(WrapMargin().violated_by(kAnchor, kAlongTheFace).has_value());
  EXPECT_FALSE(WrapMargin(map, 0.0, 0.0).violated_by(kAnchor, kAlongTheFace).has_value());
  EXPECT_THROW(WrapMargin(map, -0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(WrapMargin(map, 0.1, -0.1), std::invalid_argument);
  EXPECT_THROW(WrapMargin(map, 0.1, 0.2), std::invalid_argument);  // approach above the margin
  EXPECT_THROW(WrapMargin(map, std::numeric_limits<double>::infinity(), 0.0),
               std::invalid_argument);
  EXPECT_THROW(WrapMargin(map, 0.1, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  EXPECT_THROW(WrapMargin(map, 0.1, 0.0).violated_within(kAnchor, kAlongTheFace, 0.2),
               std::invalid_argument);  // the grown map does not cover that reach
}

TEST(WrapMargin, SaysWhichEdgeHowFarAndWhichKey) {
  const WrapMargin rule(iros_column().map, 0.1, 0.02);
  const std::optional<WanderContact> edge = rule.violated_by(kAnchor, kAlongTheFace);
  ASSERT_TRUE(edge.has_value());
  const std::string message = rule.describe(*edge);
  EXPECT_NE(message.find("'cardboard-shaft'"), std::string::npos) << message;
  EXPECT_NE(message.find("0.1 m"), std::string::npos) << message;
  EXPECT_NE(message.find("uav.wrap_margin"), std::string::npos) << message;
  const WrapMargin approaching = rule.approaching();
  const std::string approach =
      approaching.describe(*approaching.violated_by(kAnchor, kAlongTheFace));
  EXPECT_NE(approach.find("0.02 m"), std::string::npos) << approach;
  EXPECT_NE(approach.find("uav.approach_wrap_margin"), std::string::npos) << approach;
}

}  // namespace
}  // namespace tava
