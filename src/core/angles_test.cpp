#include "tava/core/angles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/test_constants.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

using test_support::kPi;

TEST(Angles, WrapIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(2 * kPi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrap_angle(-2 * kPi - 0.5), -0.5, 1e-12);
  Rng rng = make_rng(1);
  std::uniform_real_distribution<double> angle(-100.0, 100.0);
  for (int trial = 0; trial < 10000; ++trial) {
    const double raw = angle(rng);
    const double wrapped = wrap_angle(raw);
    EXPECT_GT(wrapped, -kPi);
    EXPECT_LE(wrapped, kPi);
    EXPECT_NEAR(std::remainder(raw - wrapped, 2 * kPi), 0.0, 1e-9);
  }
}

TEST(Angles, UnwrapMakesASequenceContinuous) {
  // An azimuth turning steadily counter-clockwise through +-pi, read wrapped.
  double unwrapped = 0.0;
  for (int step = 0; step <= 1000; ++step) {
    const double truth = 0.02 * step;  // reaches 20 rad, about 3 turns
    unwrapped = unwrap_angle(unwrapped, wrap_angle(truth));
    EXPECT_NEAR(unwrapped, truth, 1e-9);
  }
}

TEST(Angles, DifferenceTakesTheShortWay) {
  EXPECT_NEAR(angle_difference(deg_to_rad(170), deg_to_rad(-170)), deg_to_rad(-20), 1e-12);
  EXPECT_NEAR(angle_difference(deg_to_rad(-170), deg_to_rad(170)), deg_to_rad(20), 1e-12);
  EXPECT_NEAR(rad_to_deg(deg_to_rad(33.0)), 33.0, 1e-12);
}

}  // namespace
}  // namespace tava
