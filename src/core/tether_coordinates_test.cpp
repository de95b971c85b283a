#include "tava/core/tether_coordinates.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/test_constants.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

using test_support::kPi;

TEST(TetherCoordinates, AxesMapAsTheDesignSays) {
  // +x: azimuth 0, elevation 0; +y: azimuth +90 deg; +z: elevation +90 deg.
  const TetherCoordinates forward = to_tether({2.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(forward.length, 2.0);
  EXPECT_DOUBLE_EQ(forward.elevation, 0.0);
  EXPECT_DOUBLE_EQ(forward.azimuth, 0.0);
  const TetherCoordinates left = to_tether({0.0, 3.0, 0.0});
  EXPECT_DOUBLE_EQ(left.azimuth, kPi / 2);
  const TetherCoordinates up = to_tether({0.0, 0.0, 1.5});
  EXPECT_DOUBLE_EQ(up.elevation, kPi / 2);
  EXPECT_DOUBLE_EQ(up.azimuth, 0.0);  // undefined, reported as 0 rather than NaN
  const TetherCoordinates origin = to_tether(Vec3::Zero());
  EXPECT_EQ(origin.length, 0.0);
  EXPECT_FALSE(std::isnan(origin.elevation));
  EXPECT_FALSE(std::isnan(origin.azimuth));
}

TEST(TetherCoordinates, RoundTripOnRandomPoints) {
  Rng rng = make_rng(7);
  std::uniform_real_distribution<double> coordinate(-20.0, 20.0);
  for (int trial = 0; trial < 10000; ++trial) {
    const Vec3 point(coordinate(rng), coordinate(rng), coordinate(rng));
    const TetherCoordinates tether = to_tether(point);
    EXPECT_GE(tether.elevation, -kPi / 2);
    EXPECT_LE(tether.elevation, kPi / 2);
    EXPECT_GT(tether.azimuth, -kPi - 1e-12);
    EXPECT_LE(tether.azimuth, kPi);
    EXPECT_LT((to_cartesian(tether) - point).norm(), 1e-12 * (1.0 + point.norm()));
  }
}

TEST(TetherCoordinates, RoundTripFromTetherSide) {
  Rng rng = make_rng(11);
  std::uniform_real_distribution<double> length(0.1, 30.0);
  std::uniform_real_distribution<double> elevation(-1.5, 1.5);
  std::uniform_real_distribution<double> azimuth(-3.1, 3.1);
  for (int trial = 0; trial < 10000; ++trial) {
    const TetherCoordinates tether{length(rng), elevation(rng), azimuth(rng)};
    const TetherCoordinates back = to_tether(to_cartesian(tether));
    EXPECT_NEAR(back.length, tether.length, 1e-12 * tether.length);
    EXPECT_NEAR(back.elevation, tether.elevation, 1e-9);
    EXPECT_NEAR(back.azimuth, tether.azimuth, 1e-9);
  }
}

TEST(TetherCoordinates, JacobianMatchesCentralDifferences) {
  Rng rng = make_rng(3);
  std::uniform_real_distribution<double> length(0.5, 15.0);
  std::uniform_real_distribution<double> elevation(-1.4, 1.4);
  std::uniform_real_distribution<double> azimuth(-3.0, 3.0);
  constexpr double kStep = 1e-6;
  for (int trial = 0; trial < 1000; ++trial) {
    const TetherCoordinates tether{length(rng), elevation(rng), azimuth(rng)};
    const Mat3 analytic = tether_jacobian(tether);
    for (int column = 0; column < 3; ++column) {
      TetherCoordinates plus = tether;
      TetherCoordinates minus = tether;
      double* plus_coordinate[] = {&plus.length, &plus.elevation, &plus.azimuth};
      double* minus_coordinate[] = {&minus.length, &minus.elevation, &minus.azimuth};
      *plus_coordinate[column] += kStep;
      *minus_coordinate[column] -= kStep;
      const Vec3 numeric = (to_cartesian(plus) - to_cartesian(minus)) / (2.0 * kStep);
      EXPECT_LT((analytic.col(column) - numeric).norm(), 1e-6 * (1.0 + tether.length))
          << "column " << column;
    }
  }
}

TEST(TetherCoordinates, InverseJacobianIsTheInverse) {
  Rng rng = make_rng(5);
  std::uniform_real_distribution<double> length(0.2, 15.0);
  std::uniform_real_distribution<double> elevation(-1.5, 1.5);
  std::uniform_real_distribution<double> azimuth(-3.1, 3.1);
  for (int trial = 0; trial < 1000; ++trial) {
    const TetherCoordinates tether{length(rng), elevation(rng), azimuth(rng)};
    const TetherJacobianInverse inverse = inverse_tether_jacobian(tether);
    ASSERT_FALSE(inverse.singular());
    EXPECT_LT((inverse.matrix * tether_jacobian(tether) - Mat3::Identity()).norm(), 1e-9);
  }
}

TEST(TetherCoordinates, InverseJacobianAgainstFiniteDifferencesOfToTether) {
  const Vec3 point(1.3, -2.1, 0.8);
  const TetherJacobianInverse inverse = inverse_tether_jacobian(to_tether(point));
  constexpr double kStep = 1e-6;
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 step = Vec3::Unit(axis) * kStep;
    const TetherCoordinates plus = to_tether(point + step);
    const TetherCoordinates minus = to_tether(point - step);
    const Vec3 numeric((plus.length - minus.length) / (2 * kStep),
                       (plus.elevation - minus.elevation) / (2 * kStep),
                       (plus.azimuth - minus.azimuth) / (2 * kStep));
    EXPECT_LT((inverse.matrix.col(axis) - numeric).norm(), 1e-6);
  }
}

TEST(TetherCoordinates, SingularitiesAreReportedNotNan) {
  for (const double elevation : {kPi / 2, -kPi / 2, kPi / 2 - 1e-9}) {
    const TetherJacobianInverse zenith = inverse_tether_jacobian({3.0, elevation, 0.4});
    EXPECT_TRUE(zenith.singular());
    EXPECT_EQ(zenith.singularity, TetherSingularity::kZenith);
    EXPECT_TRUE(zenith.matrix.allFinite());
  }
  const TetherJacobianInverse origin = inverse_tether_jacobian({0.0, 0.3, 0.4});
  EXPECT_EQ(origin.singularity, TetherSingularity::kOrigin);
  EXPECT_TRUE(origin.matrix.allFinite());
  EXPECT_FALSE(inverse_tether_jacobian({3.0, 1.5, 0.4}).singular());
}

}  // namespace
}  // namespace tava
