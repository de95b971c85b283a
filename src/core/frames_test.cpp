#include "tava/core/frames.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "tava/core/error.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

TEST(TaskFrame, FrontBackLeftRight) {
  // A task at (2, 1, 0.5) acting towards +y in the world.
  const TaskFrame frame({2.0, 1.0, 0.5}, std::numbers::pi / 2);
  EXPECT_TRUE(frame.to_task({2.0, 2.0, 0.5}).isApprox(Vec3(1.0, 0.0, 0.0)));   // front
  EXPECT_TRUE(frame.to_task({2.0, 0.0, 0.5}).isApprox(Vec3(-1.0, 0.0, 0.0)));  // back
  EXPECT_TRUE(frame.to_task({1.0, 1.0, 0.5}).isApprox(Vec3(0.0, 1.0, 0.0)));   // left
  EXPECT_TRUE(frame.to_task({2.0, 1.0, 1.5}).isApprox(Vec3(0.0, 0.0, 1.0)));   // top
}

TEST(TaskFrame, RoundTrip) {
  Rng rng = make_rng(9);
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const TaskFrame frame({value(rng), value(rng), value(rng)}, value(rng));
    const Vec3 point(value(rng), value(rng), value(rng));
    EXPECT_LT((frame.to_world(frame.to_task(point)) - point).norm(), 1e-12);
  }
}

TEST(PlanarPose, BodyToWorld) {
  const PlanarPose pose{{1.0, 2.0, 0.0}, std::numbers::pi};
  EXPECT_TRUE(pose.to_world({0.5, 0.0, 0.4}).isApprox(Vec3(0.5, 2.0, 0.4)));
}

TEST(InputError, FormatsFileAndLine) {
  EXPECT_STREQ(InputError("a.yaml", 12, "bad").what(), "a.yaml:12: bad");
  EXPECT_STREQ(InputError("a.yaml", "bad").what(), "a.yaml: bad");
  EXPECT_EQ(InputError("a.yaml", 3, "bad").line(), 3);
}

}  // namespace
}  // namespace tava
