#include "tava/assist/flight_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tava/core/random.hpp"

namespace tava {
namespace {

TEST(CrossTrackError, DistanceToTheNearestSegment) {
  const std::vector<Vec3> path = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}};
  EXPECT_DOUBLE_EQ(cross_track_error(Vec3(1, 0.5, 0), path), 0.5);
  EXPECT_DOUBLE_EQ(cross_track_error(Vec3(2.5, 1, 0), path), 0.5);
  EXPECT_DOUBLE_EQ(cross_track_error(Vec3(-1, 0, 0), path), 1.0);  // beyond the first end
  EXPECT_DOUBLE_EQ(cross_track_error(Vec3(3, 3, 0), {Vec3(3, 3, 1)}), 1.0);
  EXPECT_THROW(cross_track_error(Vec3::Zero(), {}), std::invalid_argument);
}

TEST(CrossTrackError, MatchesDenseSampling) {
  auto rng = make_rng(7);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  const auto random_point = [&] { return Vec3(coordinate(rng), coordinate(rng), coordinate(rng)); };
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Vec3> path = {random_point(), random_point(), random_point()};
    const Vec3 point = random_point();
    double sampled = 1e9;
    for (std::size_t n = 1; n < path.size(); ++n) {
      for (int k = 0; k <= 20000; ++k) {
        const Vec3 on = path[n - 1] + (path[n] - path[n - 1]) * (k / 20000.0);
        sampled = std::min(sampled, (point - on).norm());
      }
    }
    EXPECT_NEAR(cross_track_error(point, path), sampled, 1e-3);
    EXPECT_LE(cross_track_error(point, path), sampled + 1e-12);
  }
}

TEST(Smoothness, StraightLineIsZeroAndASquareTurnCounts) {
  std::vector<Vec3> line;
  for (int n = 0; n <= 100; ++n) line.emplace_back(0.013 * n, 0.0, 0.0);
  EXPECT_NEAR(trajectory_smoothness(line, 0.1), 0.0, 1e-9);
  // An L, 1 m along x then 1 m along y, sampled every 0.25 m (exact in binary): 9 samples,
  // 8 steps, 7 angles between them, one of them the 90 degree corner.
  const std::vector<Vec3> corner = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  const double smoothness = trajectory_smoothness(corner, 0.25);
  EXPECT_NEAR(smoothness * 7.0, std::numbers::pi / 2.0, 1e-9);
  EXPECT_EQ(trajectory_smoothness({Vec3::Zero()}, 0.1), 0.0);
  EXPECT_THROW(trajectory_smoothness(corner, 0.0), std::invalid_argument);
}

TEST(ErrorSummary, MeanAndMax) {
  ErrorSummary summary;
  EXPECT_EQ(summary.mean(), 0.0);
  summary.add(1.0);
  summary.add(3.0);
  EXPECT_DOUBLE_EQ(summary.mean(), 2.0);
  EXPECT_DOUBLE_EQ(summary.max, 3.0);
  EXPECT_EQ(summary.count, 2U);
}

}  // namespace
}  // namespace tava
