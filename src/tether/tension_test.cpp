#include "tava/tether/tension.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "tava/core/catenary.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

constexpr double kWeight = 6.0;  // N, [Xiao2018loc: the free-body diagram for tension]

// The thrust of a hovering UAV whose tether pulls back toward the anchor with horizontal
// tension H and tangent elevation theta (azimuth phi from the anchor toward the UAV): it
// balances the weight and that pull.
Vec3 balancing_thrust(double tension, double elevation, double azimuth) {
  const Vec3 away(std::cos(azimuth), std::sin(azimuth), 0.0);
  return tension * away + Vec3(0.0, 0.0, kWeight + tension * std::tan(elevation));
}

Eigen::Quaterniond attitude_along(const Vec3& thrust, double yaw) {
  return Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), thrust) *
         Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
}

TEST(TensionFromLean, RecoversTheTensionThatBalancesTheUav) {
  Rng rng = make_rng(5);
  std::uniform_real_distribution<double> tension(0.05, 3.0);
  std::uniform_real_distribution<double> elevation(-1.2, 1.4);
  std::uniform_real_distribution<double> azimuth(-std::numbers::pi, std::numbers::pi);
  for (int trial = 0; trial < 500; ++trial) {
    const double h = tension(rng);
    const double theta = elevation(rng);
    const double phi = azimuth(rng);
    // Any length of the thrust axis: only its direction is measured.
    const Vec3 axis = balancing_thrust(h, theta, phi).normalized() * 0.3;
    ASSERT_NEAR(horizontal_tension_from_lean(axis, theta, phi, kWeight), h, 1e-9 * h) << trial;
  }
}

TEST(TensionFromLean, TheClosedFormOfTheDigest) {
  // T = G cos(beta) / sin(beta - theta) and H = T cos(theta), for a lean beta above the
  // horizontal in the tether's plane ([Xiao2018loc: the free-body diagram for tension]).
  const double beta = 80.0 * std::numbers::pi / 180.0;
  const double theta = 45.0 * std::numbers::pi / 180.0;
  const Vec3 axis(std::cos(beta), 0.0, std::sin(beta));
  const double tension = kWeight * std::cos(beta) / std::sin(beta - theta);
  EXPECT_NEAR(tension, 1.82, 0.005);  // the digest's example: T = 1.82 N
  EXPECT_NEAR(horizontal_tension_from_lean(axis, theta, 0.0, kWeight), tension * std::cos(theta),
              1e-12);
}

TEST(TensionFromLean, NoSolutionIsNaN) {
  // Leaning toward the anchor, upright, or leaning less than the tether's tangent.
  EXPECT_TRUE(std::isnan(horizontal_tension_from_lean({-0.1, 0.0, 1.0}, 0.3, 0.0, kWeight)));
  EXPECT_TRUE(std::isnan(horizontal_tension_from_lean({0.0, 0.0, 1.0}, 0.3, 0.0, kWeight)));
  EXPECT_TRUE(std::isnan(horizontal_tension_from_lean({1.0, 0.0, 0.5}, 1.2, 0.0, kWeight)));
  EXPECT_TRUE(
      std::isnan(horizontal_tension_from_lean({0.1, 0.0, 1.0}, std::nan(""), 0.0, kWeight)));
  EXPECT_TRUE(
      std::isnan(horizontal_tension_from_lean(Vec3::Constant(std::nan("")), 0.3, 0.0, kWeight)));
}

TEST(TensionEstimator, ConvergesFromThePriorThroughAttitudeNoise) {
  TensionEstimateConfig config;
  config.prior_tension = 0.19;
  TensionEstimator estimator(config);
  EXPECT_DOUBLE_EQ(estimator.horizontal_tension(), 0.19);
  Rng rng = make_rng(3);
  std::normal_distribution<double> noise(0.0, 0.002);  // rad, the simulator's attitude noise
  const double truth = 0.4;
  const double elevation = 0.5;
  const double azimuth = 1.0;
  for (int tick = 0; tick < 600; ++tick) {  // 30 s at 20 Hz
    const Vec3 thrust = balancing_thrust(truth, elevation, azimuth);
    const Eigen::Quaterniond wobble =
        Eigen::AngleAxisd(noise(rng), Vec3::UnitX()) * Eigen::AngleAxisd(noise(rng), Vec3::UnitY());
    estimator.update(wobble * attitude_along(thrust, 0.7 * tick), elevation, azimuth, 0.05);
  }
  EXPECT_NEAR(estimator.horizontal_tension(), truth, 0.02 * truth);
  EXPECT_EQ(estimator.samples_used(), 600U);
  EXPECT_NEAR(estimator.catenary_parameter(),
              estimator.horizontal_tension() / (config.tether_density * kStandardGravity), 1e-12);
}

TEST(TensionEstimator, DropsSamplesItCannotTrust) {
  TensionEstimator estimator;
  const double prior = estimator.horizontal_tension();
  // A tether straight up: its azimuth, so "away", is noise.
  estimator.update(attitude_along(balancing_thrust(0.5, 1.55, 0.0), 0.0), 1.55, 0.0, 0.05);
  // Upright thrust (no lean: no tension), and a lean of an acceleration (far above the bound).
  estimator.update(Eigen::Quaterniond::Identity(), 0.3, 0.0, 0.05);
  estimator.update(attitude_along(balancing_thrust(20.0, 0.3, 0.0), 0.0), 0.3, 0.0, 0.05);
  // Bad time steps.
  estimator.update(attitude_along(balancing_thrust(0.5, 0.3, 0.0), 0.0), 0.3, 0.0, -0.05);
  estimator.update(attitude_along(balancing_thrust(0.5, 0.3, 0.0), 0.0), 0.3, 0.0, std::nan(""));
  EXPECT_EQ(estimator.samples_used(), 0U);
  EXPECT_DOUBLE_EQ(estimator.horizontal_tension(), prior);
}

TEST(TensionEstimator, RejectsBadConfigurations) {
  const auto with = [](auto change) {
    TensionEstimateConfig config;
    change(config);
    return config;
  };
  EXPECT_THROW(TensionEstimator(with([](auto& c) { c.uav_weight = 0.0; })), std::invalid_argument);
  EXPECT_THROW(TensionEstimator(with([](auto& c) { c.tether_density = -1.0; })),
               std::invalid_argument);
  EXPECT_THROW(TensionEstimator(with([](auto& c) { c.time_constant = std::nan(""); })),
               std::invalid_argument);
  EXPECT_THROW(TensionEstimator(with([](auto& c) { c.prior_tension = 10.0; })),
               std::invalid_argument);
  EXPECT_THROW(TensionEstimator(with([](auto& c) { c.min_elevation_cos = 1.5; })),
               std::invalid_argument);
  EXPECT_NO_THROW(TensionEstimator{});
}

}  // namespace
}  // namespace tava
