#include "tava/assist/executor.hpp"

#include "tava/assist/stepped_flight.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tava/core/tether_coordinates.hpp"

namespace tava {
namespace {

// A vehicle on a straight, massless tether from the origin that follows rate commands
// exactly; it can be told to corrupt its telemetry, to test the executor's hold rule.
class IdealVehicle final : public SteppedVehicle {
 public:
  void advance() override {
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
    if (!(time_ >= silent_from_ && time_ < silent_until_)) latest_ = telemetry;
  }
  std::optional<Telemetry> latest_telemetry() const override { return latest_; }
  double time() const override { return time_; }
  void send(const VehicleCommand& command) override {
    check_command(command, limits_);
    command_ = command;
    ++commands_sent;
    if (time_ >= corrupt_from_ || (time_ >= silent_from_ + 0.25 && time_ < silent_until_)) {
      moved_while_blind |= command.length_rate != 0.0 || command.elevation_rate != 0.0 ||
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
  // No samples arrive over [from, until): a lost link.
  void silence(double from, double until) {
    silent_from_ = from;
    silent_until_ = until;
  }

  int commands_sent = 0;
  bool moved_while_blind = false;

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
  double silent_from_ = std::numeric_limits<double>::infinity();
  double silent_until_ = std::numeric_limits<double>::infinity();
  std::optional<Telemetry> latest_;
};

std::vector<PlannedWaypoint> straight_path(const std::vector<Vec3>& points) {
  return waypoints_with_stack(ContactStack(Vec3::Zero()), points);
}

ExecutionResult take_off(SteppedVehicle& vehicle, Executor& executor) {
  executor.take_off();
  return fly_activity(vehicle, executor);
}

ExecutorConfig straight_config(double bad_input_limit = ExecutorConfig{}.bad_input_limit) {
  ExecutorConfig config;
  config.follower.localization = LocalizationModel::kStraight;
  config.bad_input_limit = bad_input_limit;
  return config;
}

TEST(Executor, TakesOffAndFliesEveryWaypoint) {
  IdealVehicle vehicle;
  Executor executor(vehicle.limits(), vehicle.telemetry_period(), straight_config());
  ASSERT_EQ(take_off(vehicle, executor).outcome, ExecutionOutcome::kCompleted);
  const std::vector<Vec3> points = {{0.5, 0.0, 1.0}, {1.5, 0.5, 1.2}, {1.0, 1.5, 1.5}};
  const Vec3 task(2.0, 2.0, 0.0);
  executor.follow(straight_path(points), task, 2.0);
  const ExecutionResult result = fly_activity(vehicle, executor);
  EXPECT_EQ(result.outcome, ExecutionOutcome::kCompleted) << result.reason;
  EXPECT_EQ(result.waypoints_reached, points.size());
  EXPECT_LT((vehicle.position() - points.back()).norm(), 0.4);
  EXPECT_GT(result.end_time - result.start_time, 2.0);  // the hold at the end
}

TEST(Executor, HoldsOnBadTelemetryThenAborts) {
  IdealVehicle vehicle;
  const ExecutorConfig config = straight_config(1.0);
  Executor executor(vehicle.limits(), vehicle.telemetry_period(), config);
  ASSERT_EQ(take_off(vehicle, executor).outcome, ExecutionOutcome::kCompleted);
  vehicle.corrupt_from(3.0);
  const std::vector<Vec3> points = {{0.5, 0.0, 1.0}, {3.0, 0.0, 1.0}};
  executor.follow(straight_path(points), Vec3(4.0, 0.0, 0.0));
  const ExecutionResult result = fly_activity(vehicle, executor);
  EXPECT_EQ(result.outcome, ExecutionOutcome::kAborted);
  EXPECT_NE(result.reason.find("inputs bad"), std::string::npos) << result.reason;
  EXPECT_FALSE(vehicle.moved_while_blind);  // it never flew on while blind
  EXPECT_NEAR(result.holding_time, 1.0, 0.11);
}

TEST(Executor, HoldsWhenTheEstimateIsImplausible) {
  IdealVehicle vehicle;
  ExecutorConfig config = straight_config(1.0);
  // A wall at x = 1 that the estimate may not cross.
  config.estimate_plausible = [](const Vec3& estimate) { return estimate.x() < 1.0; };
  Executor executor(vehicle.limits(), vehicle.telemetry_period(), config);
  ASSERT_EQ(take_off(vehicle, executor).outcome, ExecutionOutcome::kCompleted);
  executor.follow(straight_path({{0.5, 0.0, 1.0}, {3.0, 0.0, 1.0}}), Vec3(4.0, 0.0, 0.0));
  const ExecutionResult result = fly_activity(vehicle, executor);
  EXPECT_EQ(result.outcome, ExecutionOutcome::kAborted);
  EXPECT_NE(result.reason.find("cannot be"), std::string::npos) << result.reason;
  EXPECT_LT(vehicle.position().x(), 1.2);  // it stopped at the wall, not at the waypoint
}

TEST(Executor, RefusesToFlyWhenNotFlying) {
  IdealVehicle vehicle;  // never took off
  Executor executor(vehicle.limits(), vehicle.telemetry_period(), straight_config());
  executor.follow(straight_path({{0.5, 0.0, 1.0}, {1.0, 0.0, 1.0}}), Vec3::Zero());
  const ExecutionResult result = fly_activity(vehicle, executor);
  EXPECT_EQ(result.outcome, ExecutionOutcome::kNotFlying);
  EXPECT_EQ(vehicle.commands_sent, 1);  // only the zero command of the stop
}

TEST(Executor, TimesOut) {
  IdealVehicle vehicle;
  ExecutorConfig config = straight_config();
  config.path_timeout = 2.0;
  Executor executor(vehicle.limits(), vehicle.telemetry_period(), config);
  ASSERT_EQ(take_off(vehicle, executor).outcome, ExecutionOutcome::kCompleted);
  executor.follow(straight_path({{0.5, 0.0, 1.0}, {5.0, 0.0, 1.0}}), Vec3::Zero());
  const ExecutionResult result = fly_activity(vehicle, executor);
  EXPECT_EQ(result.outcome, ExecutionOutcome::kTimedOut);
}

// A lost link is no new samples: within telemetry_timeout the last command stands, then it
// holds on zero rates, and after bad_input_limit it gives up.
TEST(Executor, ALostLinkHoldsOnZeroRatesThenAborts) {
  IdealVehicle vehicle;
  const ExecutorConfig config = straight_config(1.0);
  Executor executor(vehicle.limits(), vehicle.telemetry_period(), config);
  ASSERT_EQ(take_off(vehicle, executor).outcome, ExecutionOutcome::kCompleted);
  vehicle.silence(3.0, std::numeric_limits<double>::infinity());
  executor.follow(straight_path({{0.5, 0.0, 1.0}, {3.0, 0.0, 1.0}}), Vec3(4.0, 0.0, 0.0));
  const ExecutionResult result = fly_activity(vehicle, executor);
  EXPECT_EQ(result.outcome, ExecutionOutcome::kAborted);
  EXPECT_NE(result.reason.find("no telemetry for"), std::string::npos) << result.reason;
  EXPECT_FALSE(vehicle.moved_while_blind);
  // It gave up 1 s after the link had been silent for telemetry_timeout.
  EXPECT_NEAR(result.end_time, 3.0 + config.telemetry_timeout + config.bad_input_limit, 0.11);
}

TEST(Executor, ItFliesOnWhenTheLinkComesBack) {
  IdealVehicle vehicle;
  const ExecutorConfig config = straight_config(2.0);
  Executor executor(vehicle.limits(), vehicle.telemetry_period(), config);
  ASSERT_EQ(take_off(vehicle, executor).outcome, ExecutionOutcome::kCompleted);
  vehicle.silence(3.0, 4.0);
  const std::vector<Vec3> points = {{0.5, 0.0, 1.0}, {3.0, 0.0, 1.0}};
  executor.follow(straight_path(points), Vec3(4.0, 0.0, 0.0));
  const ExecutionResult result = fly_activity(vehicle, executor);
  EXPECT_EQ(result.outcome, ExecutionOutcome::kCompleted) << result.reason;
  EXPECT_FALSE(vehicle.moved_while_blind);
  EXPECT_NEAR(result.holding_time, 1.0 - config.telemetry_timeout, 0.11);
  EXPECT_LT((vehicle.position() - points.back()).norm(), 0.4);
}

// The executor is stepped, never waits: without telemetry a step returns zero rates at once,
// and a tick between two samples repeats the last command without ticking the follower again.
TEST(Executor, AStepNeverWaitsAndRepeatsItsCommandBetweenSamples) {
  IdealVehicle vehicle;
  Executor executor(vehicle.limits(), vehicle.telemetry_period(), straight_config());
  const ExecutorTick idle = executor.step(0.0, std::nullopt);
  EXPECT_TRUE(holds_still(idle.command));
  EXPECT_FALSE(idle.result.has_value());
  ASSERT_EQ(take_off(vehicle, executor).outcome, ExecutionOutcome::kCompleted);

  executor.follow(straight_path({{0.5, 0.0, 1.0}, {3.0, 0.0, 1.0}}), Vec3(4.0, 0.0, 0.0));
  for (int i = 0; i < 10; ++i) {
    vehicle.advance();
    apply(executor.step(vehicle.time(), vehicle.latest_telemetry()).command, FlightRequest::kNone,
          vehicle);
  }
  vehicle.advance();
  const std::optional<Telemetry> sample = vehicle.latest_telemetry();
  const ExecutorTick first = executor.step(vehicle.time(), sample);
  ASSERT_FALSE(holds_still(first.command));
  const ExecutorTick between = executor.step(vehicle.time() + 0.02, sample);
  EXPECT_EQ(between.command.length_rate, first.command.length_rate);
  EXPECT_EQ(between.command.elevation_rate, first.command.elevation_rate);
  EXPECT_EQ(between.command.azimuth_rate, first.command.azimuth_rate);
  EXPECT_EQ(between.status.waypoint, first.status.waypoint);
  // The same sample past telemetry_timeout is no telemetry: zero rates, and why.
  const ExecutorTick stale = executor.step(vehicle.time() + 0.3, sample);
  EXPECT_TRUE(holds_still(stale.command));
  EXPECT_TRUE(stale.status.holding);
  EXPECT_NE(stale.status.hold_reason.find("no telemetry for 0.30 s"), std::string::npos)
      << stale.status.hold_reason;
  EXPECT_FALSE(stale.result.has_value());
}

}  // namespace
}  // namespace tava
