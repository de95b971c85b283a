#include "tava/tether/primitives.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "core/test_constants.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

using test_support::kHalfPi;

PositionControlConfig proportional_only(double length, double elevation, double azimuth) {
  PositionControlConfig config;
  config.length = {length, 0.0, 0.0};
  config.elevation = {elevation, 0.0, 0.0};
  config.azimuth = {azimuth, 0.0, 0.0};
  return config;
}

TEST(PositionPrimitive, ProportionalSignsAndValues) {
  PositionPrimitive primitive(PositionControlConfig{}, RateLimits{});
  const TetherRateCommand rates = primitive.update({2.2, 0.5, 0.3}, {2.0, 0.7, 0.1}, 0.05);
  EXPECT_NEAR(rates.length_rate, 0.25 * 0.2, 1e-12);      // pay out: too short
  EXPECT_NEAR(rates.elevation_rate, 0.25 * -0.2, 1e-12);  // descend: too high
  EXPECT_NEAR(rates.azimuth_rate, 0.2 * 0.2, 1e-12);      // counter-clockwise
}

// Flies a step with the primitive on an ideal vehicle (the rates integrate exactly) and
// returns the largest distance of the trajectory from the straight segment, over the step.
double largest_deviation_of_step(const PositionControlConfig& config, const Vec3& from,
                                 const Vec3& to) {
  PositionPrimitive primitive(config, RateLimits{});
  const TetherCoordinates desired = to_tether(to);
  TetherCoordinates state = to_tether(from);
  const Vec3 along = (to - from).normalized();
  double largest = 0.0;
  constexpr double kDt = 0.05;
  for (int tick = 0; tick < 2000; ++tick) {
    const TetherRateCommand rates = primitive.update(desired, state, kDt);
    state.length += rates.length_rate * kDt;
    state.elevation += rates.elevation_rate * kDt;
    state.azimuth += rates.azimuth_rate * kDt;
    const Vec3 offset = to_cartesian(state) - from;
    largest = std::max(largest, (offset - offset.dot(along) * along).norm());
  }
  EXPECT_LT((to_cartesian(state) - to).norm(), 1e-3);  // it arrived
  return largest / (to - from).norm();
}

// The mission's grazes came from a reel loop four times faster than the angle loops: the UAV
// was reeled toward its anchor, a contact on the obstacle, before it swung round. With the
// loops' time constants matched, a waypoint step flies close to its straight segment.
TEST(PositionPrimitive, DefaultGainsFlyAStepNearlyStraight) {
  Rng random = make_rng(5);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  double largest_default = 0.0;
  double largest_fast_reel = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    // Steps of 0.2-0.4 m (waypoints within the acceptance radius), 0.4-1.2 m from the
    // anchor and away from the zenith, where the azimuth loop pauses.
    Vec3 from(coordinate(random), coordinate(random), 0.4 * coordinate(random));
    from = from.normalized() * (0.8 + 0.4 * coordinate(random));
    Vec3 step(coordinate(random), coordinate(random), coordinate(random));
    const Vec3 to = from + step.normalized() * (0.3 + 0.1 * coordinate(random));
    if (std::abs(to_tether(to).elevation) > 1.0 || std::abs(to_tether(from).elevation) > 1.0) {
      continue;
    }
    largest_default =
        std::max(largest_default, largest_deviation_of_step(PositionControlConfig{}, from, to));
    largest_fast_reel = std::max(
        largest_fast_reel, largest_deviation_of_step(proportional_only(1.0, 0.25, 0.2), from, to));
  }
  EXPECT_LT(largest_default, 0.15);   // of the step's length: 0.13 measured
  EXPECT_GT(largest_fast_reel, 0.3);  // 0.34: the old reel gain bowed toward the anchor
}

TEST(PositionPrimitive, EachOutputIsClampedToItsLimit) {
  const RateLimits limits;
  PositionPrimitive primitive(proportional_only(10.0, 10.0, 10.0), limits);
  TetherRateCommand rates = primitive.update({10.0, 1.0, 1.0}, {1.0, -1.0, -1.0}, 0.05);
  EXPECT_EQ(rates.length_rate, limits.length);
  EXPECT_EQ(rates.elevation_rate, limits.elevation);
  EXPECT_EQ(rates.azimuth_rate, limits.azimuth);
  rates = primitive.update({1.0, -1.0, -1.0}, {10.0, 1.0, 1.0}, 0.05);
  EXPECT_EQ(rates.length_rate, -limits.length);
  EXPECT_EQ(rates.elevation_rate, -limits.elevation);
  EXPECT_EQ(rates.azimuth_rate, -limits.azimuth);
}

TEST(PositionPrimitive, AzimuthAcrossPiTurnsTheShortWay) {
  PositionPrimitive primitive(PositionControlConfig{}, RateLimits{});
  // From 3.0 rad to -3.0 rad is +0.283 rad through pi, not -6 rad.
  TetherRateCommand rates = primitive.update({2.0, 0.5, -3.0}, {2.0, 0.5, 3.0}, 0.05);
  EXPECT_NEAR(rates.azimuth_rate, 0.2 * (2.0 * std::numbers::pi - 6.0), 1e-12);
  rates = primitive.update({2.0, 0.5, 3.0}, {2.0, 0.5, -3.0}, 0.05);
  EXPECT_NEAR(rates.azimuth_rate, -0.2 * (2.0 * std::numbers::pi - 6.0), 1e-12);
}

TEST(PositionPrimitive, NoAzimuthCommandAtTheZenith) {
  PositionControlConfig config;
  config.azimuth = {0.2, 1.0, 0.0};
  PositionPrimitive primitive(config, RateLimits{});
  // Measured straight above: the azimuth reading means nothing.
  TetherRateCommand rates = primitive.update({2.0, 1.0, 2.0}, {2.0, kHalfPi, 0.0}, 0.05);
  EXPECT_EQ(rates.azimuth_rate, 0.0);
  EXPECT_GT(rates.elevation_rate, -1.0);
  EXPECT_LT(rates.elevation_rate, 0.0);
  // Desired straight above: likewise.
  rates = primitive.update({2.0, kHalfPi, 0.0}, {2.0, 1.0, 2.0}, 0.05);
  EXPECT_EQ(rates.azimuth_rate, 0.0);
  EXPECT_GT(rates.elevation_rate, 0.0);
  // Away from it the loop resumes, its integral forgotten.
  rates = primitive.update({2.0, 1.0, 0.1}, {2.0, 1.0, 0.0}, 0.05);
  EXPECT_NEAR(rates.azimuth_rate, 0.2 * 0.1 + 1.0 * 0.1 * 0.05, 1e-12);
}

TEST(PositionPrimitive, IntegralAndDerivative) {
  PositionControlConfig config = proportional_only(0.0, 0.0, 0.0);
  config.length = {0.0, 2.0, 0.0};
  config.elevation = {0.0, 0.0, 0.5};
  PositionPrimitive primitive(config, RateLimits{});
  TetherRateCommand rates = primitive.update({1.1, 0.2, 0.0}, {1.0, 0.0, 0.0}, 1.0);
  EXPECT_NEAR(rates.length_rate, 2.0 * 0.1 * 1.0, 1e-12);
  EXPECT_EQ(rates.elevation_rate, 0.0);  // no derivative on the first call
  rates = primitive.update({1.1, 0.2, 0.0}, {1.0, 0.1, 0.0}, 1.0);
  EXPECT_NEAR(rates.length_rate, 2.0 * 0.2 * 1.0, 1e-12);
  EXPECT_NEAR(rates.elevation_rate, 0.5 * (0.1 - 0.2) / 1.0, 1e-12);
  primitive.reset();
  rates = primitive.update({1.1, 0.2, 0.0}, {1.0, 0.1, 0.0}, 1.0);
  EXPECT_NEAR(rates.length_rate, 2.0 * 0.1 * 1.0, 1e-12);
  EXPECT_EQ(rates.elevation_rate, 0.0);
}

TEST(PositionPrimitive, AntiWindup) {
  PositionControlConfig config = proportional_only(1.0, 0.0, 0.0);
  config.length = {1.0, 1.0, 0.0};
  config.integral_limit = 100.0;
  const RateLimits limits;
  PositionPrimitive primitive(config, limits);
  // A long saturated stretch: the integral must not grow while the output is clamped.
  for (int tick = 0; tick < 1000; ++tick) {
    EXPECT_EQ(primitive.update({10.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.05).length_rate, limits.length);
  }
  // Once the error is small, the output is not held at the limit by a wound-up integral.
  const TetherRateCommand rates = primitive.update({0.1, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.05);
  EXPECT_LT(rates.length_rate, 0.2);
  // And the bound caps any integral.
  PositionControlConfig bounded = config;
  bounded.length = {0.0, 1.0, 0.0};
  bounded.integral_limit = 0.05;
  PositionPrimitive capped(bounded, RateLimits{});
  for (int tick = 0; tick < 100; ++tick) {
    capped.update({0.1, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.05);
  }
  EXPECT_NEAR(capped.update({0.1, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.05).length_rate, 0.05, 1e-12);
}

TEST(PositionPrimitive, BadInput) {
  RateLimits negative;
  negative.elevation = -0.1;
  EXPECT_THROW(PositionPrimitive(PositionControlConfig{}, negative), std::invalid_argument);
  PositionPrimitive primitive(PositionControlConfig{}, RateLimits{});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(primitive.update({1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(primitive.update({1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, nan), std::invalid_argument);
  EXPECT_THROW(primitive.update({1.0, nan, 0.0}, {1.0, 0.0, 0.0}, 0.1), std::invalid_argument);
}

// Random tether coordinates outside the singularity cone, and a random target.
struct VelocityCase {
  TetherCoordinates effective;
  Vec3 position;
  Vec3 target;
};

VelocityCase random_case(Rng& rng, double cone) {
  std::uniform_real_distribution<double> length(0.5, 10.0);
  std::uniform_real_distribution<double> elevation(-kHalfPi + cone + 1e-3, kHalfPi - cone - 1e-3);
  std::uniform_real_distribution<double> azimuth(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  VelocityCase sample;
  sample.effective = {length(rng), elevation(rng), azimuth(rng)};
  const Vec3 anchor(coordinate(rng), coordinate(rng), coordinate(rng));
  sample.position = anchor + to_cartesian(sample.effective);
  sample.target = Vec3(coordinate(rng), coordinate(rng), coordinate(rng));
  return sample;
}

Vec3 cartesian_velocity(const TetherCoordinates& effective, const TetherRateCommand& rates) {
  return tether_jacobian(effective) *
         Vec3(rates.length_rate, rates.elevation_rate, rates.azimuth_rate);
}

TEST(VelocityPrimitive, UnclampedVelocityPointsAtTheTarget) {
  const VelocityControlConfig config;
  RateLimits generous;
  generous.length = generous.elevation = generous.azimuth = 1e9;
  Rng rng = make_rng(21);
  for (int trial = 0; trial < 500; ++trial) {
    const VelocityCase sample = random_case(rng, config.singularity_cone);
    const VelocityCommand command =
        velocity_command(sample.effective, sample.position, sample.target, config, generous);
    ASSERT_FALSE(command.in_cone);
    const Vec3 expected = config.speed * (sample.target - sample.position).normalized();
    EXPECT_TRUE(cartesian_velocity(sample.effective, command.rates).isApprox(expected, 1e-9));
  }
}

TEST(VelocityPrimitive, ClampedVelocityIsScaledAlongTheSameDirection) {
  VelocityControlConfig config;
  config.speed = 2.0;  // fast enough that the Fotokite's limits bind
  const RateLimits limits;
  Rng rng = make_rng(22);
  int clamped = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const VelocityCase sample = random_case(rng, config.singularity_cone);
    const VelocityCommand command =
        velocity_command(sample.effective, sample.position, sample.target, config, limits);
    const TetherRateCommand& rates = command.rates;
    const double usage = std::max({std::abs(rates.length_rate) / limits.length,
                                   std::abs(rates.elevation_rate) / limits.elevation,
                                   std::abs(rates.azimuth_rate) / limits.azimuth});
    EXPECT_LE(usage, 1.0 + 1e-12);
    const Vec3 velocity = cartesian_velocity(sample.effective, rates);
    const Vec3 direction = (sample.target - sample.position).normalized();
    EXPECT_NEAR(velocity.normalized().dot(direction), 1.0, 1e-9);
    EXPECT_LE(velocity.norm(), config.speed + 1e-9);
    if (velocity.norm() < config.speed - 1e-9) {
      ++clamped;
      EXPECT_NEAR(usage, 1.0, 1e-12);  // scaled exactly onto the binding limit
    }
  }
  EXPECT_GT(clamped, 100);
}

TEST(VelocityPrimitive, SlowsDownNearTheTarget) {
  VelocityControlConfig config;
  config.slow_down_radius = 1.0;
  const TetherCoordinates effective{3.0, 0.3, 0.2};
  const Vec3 position = to_cartesian(effective);
  const Vec3 target = position + Vec3(0.25, 0.0, 0.0);
  const VelocityCommand command =
      velocity_command(effective, position, target, config, RateLimits{});
  EXPECT_TRUE(
      cartesian_velocity(effective, command.rates).isApprox(Vec3(0.25 * config.speed, 0, 0), 1e-9));
  const VelocityCommand there = velocity_command(effective, position, position, config, {});
  EXPECT_FALSE(there.in_cone);
  EXPECT_EQ(there.rates.length_rate, 0.0);
}

TEST(VelocityPrimitive, DetectsTheSingularityCone) {
  const VelocityControlConfig config;  // 15 degree cone
  const Vec3 target(5.0, 0.0, 0.0);
  const auto in_cone = [&](const TetherCoordinates& effective) {
    return velocity_command(effective, to_cartesian(effective), target, config, RateLimits{})
        .in_cone;
  };
  EXPECT_TRUE(in_cone({2.0, kHalfPi, 0.0}));
  EXPECT_TRUE(in_cone({2.0, kHalfPi - config.singularity_cone + 1e-6, 1.0}));
  EXPECT_FALSE(in_cone({2.0, kHalfPi - config.singularity_cone - 1e-6, 1.0}));
  EXPECT_TRUE(in_cone({2.0, -kHalfPi + 0.1, 1.0}));  // straight below is singular too
  EXPECT_TRUE(in_cone({0.0, 0.3, 1.0}));             // at the anchor
  EXPECT_FALSE(in_cone({2.0, 0.0, 3.0}));
  const VelocityCommand command =
      velocity_command({2.0, kHalfPi, 0.0}, Vec3(0, 0, 2), target, config, RateLimits{});
  EXPECT_EQ(command.rates.length_rate, 0.0);
  EXPECT_EQ(command.rates.elevation_rate, 0.0);
  EXPECT_EQ(command.rates.azimuth_rate, 0.0);
}

TEST(ScaleIntoLimits, KeepsTheDirection) {
  const RateLimits limits;
  const TetherRateCommand within{0.1, -0.1, 0.1};
  const TetherRateCommand same = scale_into_limits(within, limits);
  EXPECT_EQ(same.length_rate, 0.1);
  const TetherRateCommand scaled = scale_into_limits({1.0, 0.1, -0.4}, limits);
  EXPECT_DOUBLE_EQ(scaled.length_rate, 0.5);  // the length limit binds at half
  EXPECT_DOUBLE_EQ(scaled.elevation_rate, 0.05);
  EXPECT_DOUBLE_EQ(scaled.azimuth_rate, -0.2);  // and the azimuth one equally
  RateLimits frozen;
  frozen.azimuth = 0.0;
  const TetherRateCommand none = scale_into_limits({0.1, 0.1, 0.1}, frozen);
  EXPECT_EQ(none.length_rate, 0.0);
  EXPECT_EQ(none.elevation_rate, 0.0);
}

}  // namespace
}  // namespace tava
