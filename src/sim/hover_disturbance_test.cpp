#include "tava/sim/hover_disturbance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace tava {
namespace {

TEST(HoverDisturbance, WanderHasItsStationarySpreadAndCorrelationTime) {
  HoverDisturbanceConfig config;  // 0.1 m, 1.5 s, no gusts
  HoverDisturbance disturbance(config, 99);
  constexpr double kStep = 0.01;
  // Burn in, then 4,000 s: about 1,300 correlation times.
  for (int step = 0; step < 1000; ++step) disturbance.step(kStep);
  constexpr int kSamples = 400000;
  constexpr int kLag = 150;  // one correlation time
  Vec3 sum = Vec3::Zero();
  Vec3 squares = Vec3::Zero();
  Vec3 lagged_products = Vec3::Zero();
  std::vector<Vec3> history(kLag, Vec3::Zero());
  int lagged_count = 0;
  for (int sample = 0; sample < kSamples; ++sample) {
    const Vec3 offset = disturbance.step(kStep);
    sum += offset;
    squares += offset.cwiseProduct(offset);
    if (sample >= kLag) {
      lagged_products += offset.cwiseProduct(history[sample % kLag]);
      ++lagged_count;
    }
    history[sample % kLag] = offset;
  }
  for (int axis = 0; axis < 3; ++axis) {
    const double mean = sum[axis] / kSamples;
    const double variance = squares[axis] / kSamples - mean * mean;
    EXPECT_NEAR(std::sqrt(variance), config.wander, 0.05 * config.wander) << axis;
    EXPECT_NEAR(mean, 0.0, 0.02);
    // Autocorrelation of an OU process (tau) through a first-order low-pass (s), at lag t = tau:
    // (tau e^(-t/tau) - s e^(-t/s)) / (tau - s).
    const double tau = config.wander_time;
    const double smoothing = config.wander_smoothing;
    const double expected =
        (tau * std::exp(-1.0) - smoothing * std::exp(-tau / smoothing)) / (tau - smoothing);
    const double correlation = (lagged_products[axis] / lagged_count - mean * mean) / variance;
    EXPECT_NEAR(correlation, expected, 0.05) << axis;
  }
}

TEST(HoverDisturbance, GustsArePoissonRaisedCosinePulsesInTheHorizontal) {
  HoverDisturbanceConfig config;
  config.wander = 0.0;
  config.gust_rate = 0.1;
  config.gust_strength = 0.3;
  config.gust_duration = 1.0;
  HoverDisturbance disturbance(config, 5);
  constexpr double kStep = 0.01;
  constexpr double kSeconds = 10000.0;
  int gusts = 0;
  bool was_calm = true;
  double largest = 0.0;
  for (double time = 0.0; time < kSeconds; time += kStep) {
    const Vec3 offset = disturbance.step(kStep);
    EXPECT_EQ(offset.z(), 0.0);
    largest = std::max(largest, offset.norm());
    const bool calm = disturbance.active_gusts() == 0;
    if (was_calm && !calm) ++gusts;
    was_calm = calm;
  }
  // A gust starts a new episode when none is under way: rate * T * exp(-rate * duration)
  // episodes, about 905, with a Poisson spread of about 30.
  EXPECT_NEAR(gusts,
              config.gust_rate * kSeconds * std::exp(-config.gust_rate * config.gust_duration),
              100.0);
  EXPECT_GT(largest, 0.99 * config.gust_strength);
  EXPECT_LT(largest, 2.0 * config.gust_strength);  // two gusts at most ever overlap here
}

TEST(HoverDisturbance, GustProfileIsARaisedCosine) {
  EXPECT_EQ(gust_profile(0.0, 2.0), 0.0);
  EXPECT_NEAR(gust_profile(1.0, 2.0), 1.0, 1e-15);
  EXPECT_NEAR(gust_profile(0.5, 2.0), 0.5, 1e-15);
  EXPECT_NEAR(gust_profile(2.0, 2.0), 0.0, 1e-15);
  EXPECT_EQ(gust_profile(-0.1, 2.0), 0.0);
  EXPECT_EQ(gust_profile(2.1, 2.0), 0.0);
}

TEST(HoverDisturbance, SameSeedSameOffsets) {
  HoverDisturbanceConfig config;
  config.gust_rate = 0.3;
  HoverDisturbance first(config, 17);
  HoverDisturbance second(config, 17);
  HoverDisturbance other(config, 18);
  bool differs = false;
  for (int step = 0; step < 5000; ++step) {
    const Vec3 a = first.step(0.005);
    EXPECT_EQ(a, second.step(0.005));
    differs = differs || a != other.step(0.005);
  }
  EXPECT_TRUE(differs);
}

// The formula against the process itself: the 95th percentile of the offset's length over a
// long hover (many correlation times) at the default and a doubled wander.
TEST(HoverDisturbance, WanderStaysWithinItsExcursionNineteenTimesInTwenty) {
  for (const double wander : {0.1, 0.2}) {
    HoverDisturbanceConfig config;
    config.wander = wander;
    HoverDisturbance disturbance(config, 7);
    std::vector<double> lengths;
    for (int tick = 0; tick < 400000; ++tick) {
      const double length = disturbance.step(0.05).norm();
      if (tick >= 1000) lengths.push_back(length);  // past the start at zero
    }
    std::sort(lengths.begin(), lengths.end());
    const double measured = lengths[lengths.size() * 95 / 100];
    EXPECT_NEAR(measured, wander_excursion_95(wander), 0.03 * wander_excursion_95(wander))
        << wander;
  }
  EXPECT_NEAR(wander_excursion_95(0.1), 0.2795, 1e-4);
}

TEST(HoverDisturbance, RejectsBadConfig) {
  HoverDisturbanceConfig config;
  config.wander = -0.1;
  EXPECT_THROW(HoverDisturbance(config, 1), std::invalid_argument);
  config = {};
  config.wander_time = 0.0;
  EXPECT_THROW(HoverDisturbance(config, 1), std::invalid_argument);
  config = {};
  config.gust_duration = std::nan("");
  EXPECT_THROW(HoverDisturbance(config, 1), std::invalid_argument);
}

}  // namespace
}  // namespace tava
