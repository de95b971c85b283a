#include "tava/assist/executor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tava/core/tether_coordinates.hpp"

namespace tava {
namespace {

// A vehicle on a straight, massless tether from the origin that follows rate commands
// exactly; it can be told to corrupt its telemetry, to test the executor's hold rule.
class IdealVehicle final : public TetheredVehicle {
 public:
  Telemetry wait_for_telemetry() override {
    time_ += kPeriod;
    if (state_ == FlightState::kTakingOff) {
      tether_ = to_tether(Vec3(0.0, 0.0, 1.0));
      state_ = FlightState::kFlying;
    } else if (state_ == FlightState::kFlying) {
      tether_.length += command_.length_rate * kPeriod;
      tether_.elevation += command_.elevation_rate * kPeriod;
      tether_.azimuth += command_.azimuth_rate * kPeriod;
      yaw_ += command_.yaw_rate * kPeriod;
      gimbal_ += command_.gimbal_rate * kPeriod;
    }
    Telemetry telemetry;
    telemetry.time = time_;
    telemetry.arc_length = tether_.length;
    telemetry.elevation = tether_.elevation;
    telemetry.azimuth = tether_.azimuth;
    telemetry.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_, Vec3::UnitZ()));
    telemetry.gimbal_pitch = gimbal_;
    telemetry.state = state_;
    if (time_ >= corrupt_from_) telemetry.elevation = std::numeric_limits<double>::quiet_NaN();
    return telemetry;
  }
  void send(const VehicleCommand& command) override {
    check_command(command, limits_);
    command_ = command;
    ++commands_sent;
    if (time_ >= corrupt_from_) {
      moved_while_corrupt |= command.length_rate != 0.0 || command.elevation_rate != 0.0 ||
                             command.azimuth_rate != 0.0;
    }
  }
  void take_off() override { state_ = FlightState::kTakingOff; }
  void land() override { state_ = FlightState::kPerched; }
  void motor_stop() override { state_ = FlightState::kMotorsStopped; }
  const RateLimits& limits() const override { return limits_; }
  double telemetry_period() const override { return kPeriod; }

  Vec3 position() const { return to_cartesian(tether_); }
  void corrupt_from(double time) { corrupt_from_ = time; }

  int commands_sent = 0;
  bool moved_while_corrupt = false;

 private:
  static constexpr double kPeriod = 0.05;
  RateLimits limits_;
  double time_ = 0.0;
  FlightState state_ = FlightState::kPerched;
  TetherCoordinates tether_;
  VehicleCommand command_;
  double yaw_ = 0.0;
  double gimbal_ = 0.0;
  double corrupt_from_ = std::numeric_limits<double>::infinity();
};

std::vector<PlannedWaypoint> straight_path(const std::vector<Vec3>& points) {
  return waypoints_with_stack(ContactStack(Vec3::Zero()), points);
}

ExecutorConfig straight_config() {
  ExecutorConfig config;
  config.follower.localization = LocalizationModel::kStraight;
  return config;
}

TEST(Executor, TakesOffAndFliesEveryWaypoint) {
  IdealVehicle vehicle;
  Executor executor(vehicle, straight_config());
  ASSERT_EQ(executor.take_off().outcome, ExecutionOutcome::kCompleted);
  const std::vector<Vec3> points = {{0.5, 0.0, 1.0}, {1.5, 0.5, 1.2}, {1.0, 1.5, 1.5}};
  const Vec3 task(2.0, 2.0, 0.0);
  const ExecutionResult result = executor.follow(straight_path(points), task, 2.0);
  EXPECT_EQ(result.outcome, ExecutionOutcome::kCompleted) << result.reason;
  EXPECT_EQ(result.waypoints_reached, points.size());
  EXPECT_LT((vehicle.position() - points.back()).norm(), 0.4);
  EXPECT_GT(result.end_time - result.start_time, 2.0);  // the hold at the end
}

TEST(Executor, HoldsOnBadTelemetryThenAborts) {
  IdealVehicle vehicle;
  ExecutorConfig config = straight_config();
  config.bad_input_limit = 1.0;
  Executor executor(vehicle, config);
  ASSERT_EQ(executor.take_off().outcome, ExecutionOutcome::kCompleted);
  vehicle.corrupt_from(3.0);
  const std::vector<Vec3> points = {{0.5, 0.0, 1.0}, {3.0, 0.0, 1.0}};
  const ExecutionResult result = executor.follow(straight_path(points), Vec3(4.0, 0.0, 0.0));
  EXPECT_EQ(result.outcome, ExecutionOutcome::kAborted);
  EXPECT_NE(result.reason.find("inputs bad"), std::string::npos) << result.reason;
  EXPECT_FALSE(vehicle.moved_while_corrupt);  // it never flew on while blind
  EXPECT_NEAR(result.holding_time, 1.0, 0.11);
}

TEST(Executor, HoldsWhenTheEstimateIsImplausible) {
  IdealVehicle vehicle;
  ExecutorConfig config = straight_config();
  config.bad_input_limit = 1.0;
  // A wall at x = 1 that the estimate may not cross.
  config.estimate_plausible = [](const Vec3& estimate) { return estimate.x() < 1.0; };
  Executor executor(vehicle, config);
  ASSERT_EQ(executor.take_off().outcome, ExecutionOutcome::kCompleted);
  const ExecutionResult result =
      executor.follow(straight_path({{0.5, 0.0, 1.0}, {3.0, 0.0, 1.0}}), Vec3(4.0, 0.0, 0.0));
  EXPECT_EQ(result.outcome, ExecutionOutcome::kAborted);
  EXPECT_NE(result.reason.find("cannot be"), std::string::npos) << result.reason;
  EXPECT_LT(vehicle.position().x(), 1.2);  // it stopped at the wall, not at the waypoint
}

TEST(Executor, RefusesToFlyWhenNotFlying) {
  IdealVehicle vehicle;  // never took off
  Executor executor(vehicle, straight_config());
  const ExecutionResult result =
      executor.follow(straight_path({{0.5, 0.0, 1.0}, {1.0, 0.0, 1.0}}), Vec3::Zero());
  EXPECT_EQ(result.outcome, ExecutionOutcome::kNotFlying);
  EXPECT_EQ(vehicle.commands_sent, 1);  // only the zero command of the stop
}

TEST(Executor, TimesOut) {
  IdealVehicle vehicle;
  ExecutorConfig config = straight_config();
  config.path_timeout = 2.0;
  Executor executor(vehicle, config);
  ASSERT_EQ(executor.take_off().outcome, ExecutionOutcome::kCompleted);
  const ExecutionResult result =
      executor.follow(straight_path({{0.5, 0.0, 1.0}, {5.0, 0.0, 1.0}}), Vec3::Zero());
  EXPECT_EQ(result.outcome, ExecutionOutcome::kTimedOut);
}

}  // namespace
}  // namespace tava
