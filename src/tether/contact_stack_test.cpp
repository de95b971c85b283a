#include "tava/tether/contact_stack.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "tava/tether/contact_planner.hpp"

namespace tava {
namespace {

TEST(ContactStack, StartsWithTheReelAlone) {
  const ContactStack stack(Vec3(1.0, 2.0, 0.5));
  EXPECT_EQ(stack.contact_count(), 0U);
  EXPECT_EQ(stack.previous(), nullptr);
  EXPECT_EQ(stack.active().point, Vec3(1.0, 2.0, 0.5));
  EXPECT_EQ(stack.static_length(), 0.0);
}

TEST(ContactStack, StaticLengthIsTheSumOfSegments) {
  ContactStack stack(Vec3::Zero());
  stack.push(Vec3(3.0, 0.0, 0.0), 1);
  stack.push(Vec3(3.0, 4.0, 0.0), 2);
  EXPECT_EQ(stack.contact_count(), 2U);
  EXPECT_DOUBLE_EQ(stack.active().segment_length, 4.0);
  EXPECT_DOUBLE_EQ(stack.static_length(), 7.0);
  ASSERT_NE(stack.previous(), nullptr);
  EXPECT_EQ(stack.previous()->object, 1);
  stack.pop();
  EXPECT_DOUBLE_EQ(stack.static_length(), 3.0);
  stack.pop();
  EXPECT_THROW(stack.pop(), std::logic_error);
}

TEST(ContactStack, SplitAndInverseAgree) {
  ContactStack stack(Vec3::Zero());
  stack.push(Vec3(2.0, 0.0, 1.0), 1);
  const Vec3 uav(2.0, 1.5, 3.0);
  const TetherSplit split = split_tether(stack, uav);
  EXPECT_NEAR(split.static_length, std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(split.effective.length, std::sqrt(1.5 * 1.5 + 4.0), 1e-12);
  EXPECT_NEAR(split.commanded.length, split.effective.length + split.static_length, 1e-12);
  EXPECT_EQ(split.commanded.elevation, split.effective.elevation);
  EXPECT_TRUE(position_from_tether(stack, split.commanded).isApprox(uav, 1e-12));
}

TEST(ContactStack, WaypointsWithAFixedStackCarryItsLengths) {
  ContactStack stack(Vec3::Zero());
  stack.push(Vec3(3.0, 0.0, 0.0), 1);
  const std::vector<PlannedWaypoint> path =
      waypoints_with_stack(stack, {Vec3(3.0, 4.0, 0.0), Vec3(3.0, 0.0, 2.0)});
  ASSERT_EQ(path.size(), 2U);
  EXPECT_EQ(path[1].contact_count(), 1U);
  EXPECT_EQ(path[0].active().point, Vec3(3.0, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(path[0].static_length, 3.0);
  EXPECT_DOUBLE_EQ(path[0].effective_length, 4.0);
  EXPECT_DOUBLE_EQ(path[1].effective_length, 2.0);
}

}  // namespace
}  // namespace tava
