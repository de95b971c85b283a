#include "tava/tether/view_control.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "tava/core/angles.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

// The Fotokite code's point-at-POI formulas ([Fotokite: point-at-target view control]) in its own
// frame: x forward, y up, z = -(our y). Its gimbal pitch is positive looking down.
struct FotokiteView {
  double yaw;
  double pitch_down;
};
FotokiteView fotokite_view(const Vec3& camera, const Vec3& poi) {
  const auto code = [](const Vec3& ours) { return Vec3(ours.x(), ours.z(), -ours.y()); };
  const Vec3 c = code(camera);
  const Vec3 p = code(poi);
  return {-std::atan2(p.z() - c.z(), p.x() - c.x()),
          std::atan((c.y() - p.y()) / std::hypot(c.x() - p.x(), c.z() - p.z()))};
}

TEST(ViewTowards, MatchesTheFotokiteFormulasInOurFrame) {
  Rng rng = make_rng(74);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec3 camera(coordinate(rng), coordinate(rng), coordinate(rng));
    const Vec3 target(coordinate(rng), coordinate(rng), coordinate(rng));
    const ViewAngles ours = view_towards(camera, target);
    const FotokiteView theirs = fotokite_view(camera, target);
    EXPECT_NEAR(ours.yaw, theirs.yaw, 1e-12);
    EXPECT_NEAR(ours.gimbal_pitch, -theirs.pitch_down, 1e-12);
  }
}

TEST(ViewTowards, Axes) {
  const Vec3 camera(1.0, 1.0, 2.0);
  EXPECT_NEAR(view_towards(camera, camera + Vec3(1, 0, 0)).yaw, 0.0, 1e-15);
  EXPECT_NEAR(view_towards(camera, camera + Vec3(0, 1, 0)).yaw, std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(view_towards(camera, camera + Vec3(-1, 0, 0)).yaw, std::numbers::pi, 1e-15);
  const ViewAngles down45 = view_towards(camera, camera + Vec3(0, -2, -2));
  EXPECT_NEAR(down45.yaw, -std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(down45.gimbal_pitch, -std::numbers::pi / 4, 1e-15);
  // Straight below: looking down, yaw undefined and 0.
  const ViewAngles below = view_towards(camera, Vec3(1.0, 1.0, 0.0));
  EXPECT_EQ(below.yaw, 0.0);
  EXPECT_EQ(below.gimbal_pitch, -std::numbers::pi / 2);
  const ViewAngles at = view_towards(camera, camera);
  EXPECT_EQ(at.yaw, 0.0);
  EXPECT_EQ(at.gimbal_pitch, 0.0);
}

TEST(ViewControl, ProportionalWithUnwrappedYaw) {
  const ViewControlConfig config;
  const RateLimits limits;
  const Vec3 camera = Vec3::Zero();
  // The target at yaw -3.0 while the camera looks at +3.0: turn +0.283 rad through pi.
  const Vec3 target(std::cos(-3.0), std::sin(-3.0), 0.0);
  ViewRateCommand command = view_control({3.0, 0.0}, camera, target, config, limits);
  EXPECT_NEAR(command.yaw_rate, config.yaw_gain * (2 * std::numbers::pi - 6.0), 1e-12);
  EXPECT_EQ(command.gimbal_rate, 0.0);
  EXPECT_FALSE(command.on_target);
  // Looking 0.05 rad off in yaw and 0.05 rad too high: within both tolerances.
  const Vec3 ahead_below(4.0, 0.0, -4.0);  // pitch -pi/4
  command = view_control({0.05, -std::numbers::pi / 4 + 0.05}, camera, ahead_below, config, limits);
  EXPECT_NEAR(command.yaw_rate, -config.yaw_gain * 0.05, 1e-12);
  EXPECT_NEAR(command.gimbal_rate, -config.pitch_gain * 0.05, 1e-12);
  EXPECT_TRUE(command.on_target);
  // Big errors: clamped.
  command = view_control({-1.5, 1.0}, camera, ahead_below, config, limits);
  EXPECT_EQ(command.yaw_rate, limits.yaw);  // 0.4 * 1.5 = 0.6 > 0.4
  EXPECT_EQ(command.gimbal_rate, -limits.gimbal);
  EXPECT_FALSE(command.on_target);
}

TEST(ViewControl, TargetStraightBelowNeedsNoYaw) {
  const ViewControlConfig config;
  const Vec3 camera(2.0, 3.0, 2.0);
  const Vec3 below(2.0, 3.0 + 1e-4, 0.0);  // within min_horizontal_distance of the vertical
  const ViewRateCommand command =
      view_control({2.5, -std::numbers::pi / 2 + 0.02}, camera, below, config, RateLimits{});
  EXPECT_EQ(command.yaw_rate, 0.0);
  EXPECT_TRUE(command.on_target);
  EXPECT_LT(command.gimbal_rate, 0.0);
}

TEST(ViewControl, BadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(view_control({nan, 0.0}, Vec3::Zero(), Vec3::UnitX(), {}, {}),
               std::invalid_argument);
  EXPECT_THROW(view_control({0.0, 0.0}, Vec3(nan, 0, 0), Vec3::UnitX(), {}, {}),
               std::invalid_argument);
  RateLimits negative;
  negative.gimbal = -1.0;
  EXPECT_THROW(view_control({0.0, 0.0}, Vec3::Zero(), Vec3::UnitX(), {}, negative),
               std::invalid_argument);
}

}  // namespace
}  // namespace tava
