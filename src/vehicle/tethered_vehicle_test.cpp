#include "tava/vehicle/tethered_vehicle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "core/test_constants.hpp"
#include "tava/core/angles.hpp"
#include "tava/core/random.hpp"
#include "tava/core/types.hpp"

namespace tava {
namespace {

using test_support::kPi;

TEST(FlightState, EveryStateHasAName) {
  EXPECT_STREQ(to_string(FlightState::kPerched), "perched");
  EXPECT_STREQ(to_string(FlightState::kTakingOff), "taking_off");
  EXPECT_STREQ(to_string(FlightState::kFlying), "flying");
  EXPECT_STREQ(to_string(FlightState::kLanding), "landing");
  EXPECT_STREQ(to_string(FlightState::kMotorsStopped), "motors_stopped");
}

TEST(YawOf, PureYawIsRecovered) {
  for (double yaw = -3.1; yaw <= 3.1; yaw += 0.1) {
    const Eigen::Quaterniond attitude(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    EXPECT_NEAR(yaw_of(attitude), yaw, 1e-12);
  }
  EXPECT_NEAR(std::abs(yaw_of(Eigen::Quaterniond(Eigen::AngleAxisd(kPi, Vec3::UnitZ())))), kPi,
              1e-12);
}

// Reference: the heading of the rotated body x axis, on random yaw-pitch-roll attitudes
// (pitch within +-80 degrees, where the heading is defined).
TEST(YawOf, MatchesTheRotatedBodyAxisOnRandomAttitudes) {
  Rng rng = make_rng(41);
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  std::uniform_real_distribution<double> tilt(-1.4, 1.4);
  std::uniform_real_distribution<double> scale(0.5, 2.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double expected_yaw = yaw(rng);
    const Eigen::Quaterniond attitude = Eigen::AngleAxisd(expected_yaw, Vec3::UnitZ()) *
                                        Eigen::AngleAxisd(tilt(rng), Vec3::UnitY()) *
                                        Eigen::AngleAxisd(tilt(rng), Vec3::UnitX());
    const Vec3 body_x = attitude.toRotationMatrix().col(0);
    EXPECT_NEAR(angle_difference(yaw_of(attitude), std::atan2(body_x.y(), body_x.x())), 0.0, 1e-12);
    EXPECT_NEAR(angle_difference(yaw_of(attitude), expected_yaw), 0.0, 1e-12);
    // A quaternion that is not unit length describes the same rotation.
    const Eigen::Quaterniond scaled(attitude.coeffs() * scale(rng));
    EXPECT_NEAR(angle_difference(yaw_of(scaled), expected_yaw), 0.0, 1e-12);
  }
}

TEST(CheckCommand, AcceptsCommandsWithinTheLimits) {
  const RateLimits limits;
  EXPECT_NO_THROW(check_command(VehicleCommand{}, limits));
  const VehicleCommand at_limits{limits.length, -limits.elevation, limits.azimuth, -limits.yaw,
                                 limits.gimbal};
  EXPECT_NO_THROW(check_command(at_limits, limits));
  // Rounding in a clamp is absorbed.
  VehicleCommand rounded;
  rounded.azimuth_rate = limits.azimuth * (1.0 + 1e-12);
  EXPECT_NO_THROW(check_command(rounded, limits));
}

TEST(CheckCommand, RejectsEachFieldOverItsLimitByName) {
  const RateLimits limits;
  const struct {
    double VehicleCommand::*field;
    double limit;
    const char* name;
  } fields[] = {
      {&VehicleCommand::length_rate, limits.length, "length_rate"},
      {&VehicleCommand::elevation_rate, limits.elevation, "elevation_rate"},
      {&VehicleCommand::azimuth_rate, limits.azimuth, "azimuth_rate"},
      {&VehicleCommand::yaw_rate, limits.yaw, "yaw_rate"},
      {&VehicleCommand::gimbal_rate, limits.gimbal, "gimbal_rate"},
  };
  const double bad_values[] = {std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()};
  for (const auto& field : fields) {
    for (const double sign : {1.0, -1.0}) {
      VehicleCommand command;
      command.*field.field = sign * field.limit * (1.0 + 1e-6);
      try {
        check_command(command, limits);
        ADD_FAILURE() << field.name << " over its limit was accepted";
      } catch (const CommandError& error) {
        EXPECT_NE(std::string(error.what()).find(field.name), std::string::npos) << error.what();
      }
    }
    for (const double bad : bad_values) {
      VehicleCommand command;
      command.*field.field = bad;
      EXPECT_THROW(check_command(command, limits), CommandError) << field.name << " " << bad;
    }
  }
}

TEST(CheckCommand, CommandErrorIsAnInvalidArgument) {
  VehicleCommand command;
  command.yaw_rate = std::nan("");
  EXPECT_THROW(check_command(command, RateLimits{}), std::invalid_argument);
}

}  // namespace
}  // namespace tava
