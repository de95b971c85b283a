#include "tava/tether/path_follower.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/test_constants.hpp"
#include "tava/core/angles.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

using test_support::kHalfPi;
constexpr double kTick = 0.05;  // 20 Hz, the simulator's telemetry period
using test_support::kNaN;

std::vector<PlannedWaypoint> plan(const ContactStack& stack, const std::vector<Vec3>& positions) {
  return waypoints_with_stack(stack, positions);
}

// A perfect tethered UAV: the tether is wrapped as `stack` says and its free segment is a
// straight line or a catenary (as `model`); the commanded rates are integrated exactly on what
// the sensors read (arc length and tangent angles), so localization with the same model is
// exact and only the controllers are under test.
class KinematicUav {
 public:
  KinematicUav(const ContactStack& stack, LocalizationModel model, const Vec3& start,
               const ViewAngles& view)
      : stack_(stack),
        model_(model),
        free_(sensed_of_free_segment(to_tether(start - stack.active().point), model)),
        view_(view) {}

  TetherReading reading() const {
    return {free_.length + stack_.static_length(), free_.elevation, free_.azimuth};
  }
  const ViewAngles& view() const { return view_; }
  Vec3 position() const {
    return stack_.active().point + to_cartesian(chord_of_free_segment(free_, model_));
  }

  void fly(const FollowerCommand& command, double dt) {
    free_.length = std::max(0.0, free_.length + command.tether.length_rate * dt);
    free_.elevation += command.tether.elevation_rate * dt;
    free_.azimuth += command.tether.azimuth_rate * dt;
    // The sensor reports an elevation past the zenith from the other side.
    if (free_.elevation > kHalfPi) {
      free_.elevation = std::numbers::pi - free_.elevation;
      free_.azimuth += std::numbers::pi;
    }
    free_.azimuth = wrap_angle(free_.azimuth);
    view_.yaw = wrap_angle(view_.yaw + command.view.yaw_rate * dt);
    view_.gimbal_pitch += command.view.gimbal_rate * dt;
  }

 private:
  ContactStack stack_;
  LocalizationModel model_;
  TetherCoordinates free_;
  ViewAngles view_;
};

struct Flight {
  bool finished = false;
  int ticks = 0;
  std::vector<std::size_t> waypoints;  // the waypoint index after each tick
  double azimuth_travel = 0.0;         // total |change| of the sensed azimuth, rad
  bool used_position_in_cone = false;
  bool commands_within_limits = true;
  std::vector<Vec3> positions;  // the true position after each tick
};

Flight fly(PathFollower& follower, KinematicUav& uav, int max_ticks, const RateLimits& limits) {
  Flight flight;
  double last_azimuth = uav.reading().azimuth;
  for (; flight.ticks < max_ticks && !follower.status().finished; ++flight.ticks) {
    const FollowerCommand command = follower.tick(uav.reading(), uav.view(), kTick);
    const FollowerStatus& status = follower.status();
    EXPECT_FALSE(status.holding) << status.hold_reason;
    EXPECT_TRUE(status.estimate.isApprox(uav.position(), 1e-9) ||
                (status.estimate - uav.position()).norm() < 1e-9);
    flight.waypoints.push_back(status.waypoint);
    flight.used_position_in_cone = flight.used_position_in_cone || status.used_position_in_cone;
    const double slack = 1.0 + 1e-9;
    flight.commands_within_limits =
        flight.commands_within_limits &&
        std::abs(command.tether.length_rate) <= limits.length * slack &&
        std::abs(command.tether.elevation_rate) <= limits.elevation * slack &&
        std::abs(command.tether.azimuth_rate) <= limits.azimuth * slack &&
        std::abs(command.view.yaw_rate) <= limits.yaw * slack &&
        std::abs(command.view.gimbal_rate) <= limits.gimbal * slack;
    uav.fly(command, kTick);
    flight.positions.push_back(uav.position());
    flight.azimuth_travel += std::abs(angle_difference(uav.reading().azimuth, last_azimuth));
    last_azimuth = uav.reading().azimuth;
  }
  flight.finished = follower.status().finished;
  return flight;
}

void expect_visits_in_order(const Flight& flight, std::size_t count) {
  ASSERT_FALSE(flight.waypoints.empty());
  std::size_t previous = 0;
  for (const std::size_t index : flight.waypoints) {
    EXPECT_GE(index, previous);
    EXPECT_LE(index, previous + 1);  // no waypoint skipped on this sparse path
    previous = index;
  }
  EXPECT_EQ(previous, count - 1);
}

struct Combination {
  PrimitiveKind primitive;
  LocalizationModel model;
  const char* name;
};
constexpr Combination kCombinations[] = {
    {PrimitiveKind::kPosition, LocalizationModel::kStraight, "position, straight"},
    {PrimitiveKind::kPosition, LocalizationModel::kCatenary, "position, catenary"},
    {PrimitiveKind::kVelocity, LocalizationModel::kStraight, "velocity, straight"},
    {PrimitiveKind::kVelocity, LocalizationModel::kCatenary, "velocity, catenary"},
};

TEST(PathFollower, ReachesEveryWaypointWithBothPrimitivesAndModels) {
  const ContactStack reel(Vec3(0.5, -0.5, 0.2));
  const std::vector<Vec3> waypoints = {Vec3(1.5, 0.5, 1.5), Vec3(2.0, 1.5, 1.2),
                                       Vec3(1.0, 2.0, 2.0), Vec3(0.0, 2.5, 1.5)};
  const Vec3 view_target(3.0, 3.0, 0.0);
  const RateLimits limits;
  for (const Combination& combination : kCombinations) {
    SCOPED_TRACE(combination.name);
    PathFollowerConfig config;
    config.primitive = combination.primitive;
    config.localization = combination.model;
    PathFollower follower(plan(reel, waypoints), view_target, limits, config);
    KinematicUav uav(reel, combination.model, Vec3(1.0, -0.5, 1.0), ViewAngles{});
    const Flight flight = fly(follower, uav, 20000, limits);
    ASSERT_TRUE(flight.finished) << flight.ticks;
    expect_visits_in_order(flight, waypoints.size());
    EXPECT_TRUE(flight.commands_within_limits);
    EXPECT_LE((uav.position() - waypoints.back()).norm(), config.acceptance_radius);
    // Finished: it holds position at the last waypoint (and keeps the view).
    for (int tick = 0; tick < 400; ++tick) {
      uav.fly(follower.tick(uav.reading(), uav.view(), kTick), kTick);
    }
    EXPECT_TRUE(follower.status().finished);
    EXPECT_LE((uav.position() - waypoints.back()).norm(), 0.05);
  }
}

TEST(PathFollower, FliesAroundTwoContacts) {
  ContactStack stack(Vec3::Zero());
  stack.push(Vec3(2.0, 0.0, 2.0), 1);
  stack.push(Vec3(2.0, 2.0, 2.0), 2);
  const std::vector<Vec3> waypoints = {Vec3(3.0, 3.0, 2.5), Vec3(3.5, 2.5, 1.5),
                                       Vec3(4.0, 3.5, 2.0)};
  const RateLimits limits;
  for (const Combination& combination : kCombinations) {
    SCOPED_TRACE(combination.name);
    PathFollowerConfig config;
    config.primitive = combination.primitive;
    config.localization = combination.model;
    PathFollower follower(plan(stack, waypoints), Vec3(5.0, 5.0, 0.0), limits, config);
    EXPECT_EQ(follower.stack().contact_count(), 2U);
    KinematicUav uav(stack, combination.model, Vec3(2.5, 2.5, 2.2), ViewAngles{});
    const Flight flight = fly(follower, uav, 20000, limits);
    ASSERT_TRUE(flight.finished) << flight.ticks;
    expect_visits_in_order(flight, waypoints.size());
    EXPECT_EQ(follower.status().contact_count, 2U);
  }
}

TEST(PathFollower, CatenaryVelocityCommandsMoveTheChordAsStraightOnesMoveTheTether) {
  // The velocity primitive moves the chord; with the catenary model the follower converts the
  // chord rates into the arc-length and tangent rates the vehicle's loops act on. A catenary
  // UAV must then fly the very path a straight-tether UAV flies.
  const ContactStack reel(Vec3::Zero());
  const std::vector<Vec3> waypoints = {Vec3(2.0, 1.0, 0.5), Vec3(1.0, 2.0, 2.5),
                                       Vec3(-1.0, 1.0, 1.0)};
  const RateLimits limits;
  std::vector<Vec3> paths[2];
  for (const LocalizationModel model :
       {LocalizationModel::kStraight, LocalizationModel::kCatenary}) {
    PathFollowerConfig config;
    config.primitive = PrimitiveKind::kVelocity;
    config.localization = model;
    PathFollower follower(plan(reel, waypoints), Vec3(3.0, 0.0, 0.0), limits, config);
    KinematicUav uav(reel, model, Vec3(1.0, 0.0, 1.0), ViewAngles{});
    const Flight flight = fly(follower, uav, 20000, limits);
    ASSERT_TRUE(flight.finished);
    paths[model == LocalizationModel::kCatenary ? 1 : 0] = flight.positions;
  }
  ASSERT_EQ(paths[0].size(), paths[1].size());
  for (std::size_t tick = 0; tick < paths[0].size(); ++tick) {
    // Both integrate the rates in 5 mm steps, on different coordinates: they differ by
    // the discretization (about 2 mm here), not by the model (without the conversion the
    // catenary UAV's chord would rise at about half the rate near the horizontal).
    ASSERT_LT((paths[0][tick] - paths[1][tick]).norm(), 5e-3) << tick;
  }
}

TEST(PathFollower, CatenaryVelocityCommandMovesTheUavStraightAtTheWaypoint) {
  const ContactStack reel(Vec3::Zero());
  const RateLimits limits;
  PathFollowerConfig config;
  config.primitive = PrimitiveKind::kVelocity;
  config.localization = LocalizationModel::kCatenary;
  Rng rng = make_rng(9);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::uniform_real_distribution<double> height(0.3, 1.5);
  constexpr double kInstant = 1e-6;  // s: the velocity, not a step, is compared
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 start(coordinate(rng), coordinate(rng), height(rng));
    const Vec3 waypoint(coordinate(rng), coordinate(rng), height(rng));
    PathFollower follower(plan(reel, {waypoint}), Vec3(5.0, 0.0, 0.0), limits, config);
    KinematicUav uav(reel, LocalizationModel::kCatenary, start, ViewAngles{});
    const FollowerCommand command = follower.tick(uav.reading(), uav.view(), kTick);
    if (follower.status().finished || follower.status().used_position_in_cone) {
      continue;
    }
    uav.fly(command, kInstant);
    const Vec3 velocity = (uav.position() - start) / kInstant;
    const Vec3 direction = (waypoint - start).normalized();
    EXPECT_NEAR(velocity.normalized().dot(direction), 1.0, 1e-6);
    EXPECT_LE(velocity.norm(), config.velocity.speed * (1.0 + 1e-5));
    ++compared;
  }
  EXPECT_GT(compared, 150);
}

TEST(PathFollower, AzimuthThroughPiTurnsTheShortWay) {
  // Behind the reel, crossing the -x axis where the azimuth jumps from +pi to -pi.
  const ContactStack reel(Vec3::Zero());
  const std::vector<Vec3> waypoints = {Vec3(-2.0, 1.0, 1.0), Vec3(-2.0, 0.3, 1.0),
                                       Vec3(-2.0, -0.3, 1.0), Vec3(-2.0, -1.0, 1.0)};
  const RateLimits limits;
  for (const Combination& combination : kCombinations) {
    SCOPED_TRACE(combination.name);
    PathFollowerConfig config;
    config.primitive = combination.primitive;
    config.localization = combination.model;
    PathFollower follower(plan(reel, waypoints), Vec3(-4.0, 0.0, 0.0), limits, config);
    KinematicUav uav(reel, combination.model, Vec3(-2.0, 1.5, 1.2),
                     view_towards(Vec3(-2.0, 1.5, 1.2), Vec3(-4.0, 0.0, 0.0)));
    const Flight flight = fly(follower, uav, 20000, limits);
    ASSERT_TRUE(flight.finished) << flight.ticks;
    expect_visits_in_order(flight, waypoints.size());
    // From atan2(1.5, -2) = 143 deg to atan2(-1, -2) = -153 deg is 64 deg through pi; the
    // long way round would be 296 deg.
    EXPECT_LT(flight.azimuth_travel, deg_to_rad(90.0));
  }
}

TEST(PathFollower, VelocityPrimitiveCrossesTheZenithWithPositionControlInTheCone) {
  // From the take-off point straight above the reel, over the top and down the other side.
  const ContactStack reel(Vec3::Zero());
  const std::vector<Vec3> waypoints = {Vec3(2.0, 0.0, 2.0), Vec3(1.0, 0.2, 2.8),
                                       Vec3(0.0, 0.0, 3.0), Vec3(-1.0, -0.2, 2.8),
                                       Vec3(-2.0, 0.0, 2.0)};
  const RateLimits limits;
  for (const LocalizationModel model :
       {LocalizationModel::kStraight, LocalizationModel::kCatenary}) {
    PathFollowerConfig config;
    config.primitive = PrimitiveKind::kVelocity;
    config.localization = model;
    PathFollower follower(plan(reel, waypoints), Vec3(0.0, 4.0, 0.0), limits, config);
    KinematicUav uav(reel, model, Vec3(0.0, 0.0, 1.0), ViewAngles{});
    const Flight flight = fly(follower, uav, 40000, limits);
    ASSERT_TRUE(flight.finished) << flight.ticks;
    expect_visits_in_order(flight, waypoints.size());
    EXPECT_TRUE(flight.used_position_in_cone);
    EXPECT_TRUE(flight.commands_within_limits);
  }
}

TEST(PathFollower, ViewMustBeOnTargetWhenRequired) {
  const ContactStack reel(Vec3::Zero());
  const Vec3 waypoint(2.0, 0.0, 1.0);
  const Vec3 view_target(2.0, 3.0, 0.0);
  const TetherCoordinates there = to_tether(waypoint);
  const TetherReading reading{there.length, there.elevation, there.azimuth};
  PathFollowerConfig config;
  config.localization = LocalizationModel::kStraight;
  const ViewAngles looking_away{0.0, 0.0};  // the task is at yaw pi / 2
  {
    PathFollower follower(plan(reel, {waypoint}), view_target, RateLimits{}, config);
    const FollowerCommand command = follower.tick(reading, looking_away, kTick);
    EXPECT_FALSE(follower.status().finished);  // in place, but not looking at the task
    EXPECT_FALSE(command.view.on_target);
    EXPECT_GT(command.view.yaw_rate, 0.0);
    follower.tick(reading, view_towards(waypoint, view_target), kTick);
    EXPECT_TRUE(follower.status().finished);
  }
  config.require_view_on_target = false;
  PathFollower follower(plan(reel, {waypoint}), view_target, RateLimits{}, config);
  follower.tick(reading, looking_away, kTick);
  EXPECT_TRUE(follower.status().finished);
}

TEST(PathFollower, HoldsOnBadInputAndRecovers) {
  const ContactStack reel(Vec3::Zero());
  const std::vector<Vec3> waypoints = {Vec3(2.0, 1.0, 1.5), Vec3(1.0, 2.0, 1.5)};
  PathFollowerConfig config;
  PathFollower follower(plan(reel, waypoints), Vec3(3.0, 3.0, 0.0), RateLimits{}, config);
  KinematicUav uav(reel, config.localization, Vec3(1.0, 0.0, 1.0), ViewAngles{});
  FollowerCommand command = follower.tick(uav.reading(), uav.view(), kTick);
  ASSERT_FALSE(follower.status().holding);
  const Vec3 good_estimate = follower.status().estimate;
  EXPECT_NE(command.tether.length_rate, 0.0);

  const auto expect_hold = [&](const TetherReading& reading, const ViewAngles& view, double dt,
                               const std::string& reason_word) {
    const FollowerCommand held = follower.tick(reading, view, dt);
    const FollowerStatus& status = follower.status();
    EXPECT_TRUE(status.holding);
    EXPECT_NE(status.hold_reason.find(reason_word), std::string::npos) << status.hold_reason;
    EXPECT_EQ(held.tether.length_rate, 0.0);
    EXPECT_EQ(held.tether.elevation_rate, 0.0);
    EXPECT_EQ(held.tether.azimuth_rate, 0.0);
    EXPECT_EQ(held.view.yaw_rate, 0.0);
    EXPECT_EQ(held.view.gimbal_rate, 0.0);
    EXPECT_EQ(status.estimate, good_estimate);  // the last good one
  };
  TetherReading reading = uav.reading();
  reading.elevation = kNaN;
  expect_hold(reading, uav.view(), kTick, "tether");
  reading = uav.reading();
  reading.arc_length = std::numeric_limits<double>::infinity();
  expect_hold(reading, uav.view(), kTick, "tether");
  reading.arc_length = -1.0;  // negative: nothing to localize with
  expect_hold(reading, uav.view(), kTick, "negative");
  expect_hold(uav.reading(), ViewAngles{kNaN, 0.0}, kTick, "view");
  expect_hold(uav.reading(), uav.view(), 0.0, "time");
  expect_hold(uav.reading(), uav.view(), -kTick, "time");
  expect_hold(uav.reading(), uav.view(), kNaN, "time");

  command = follower.tick(uav.reading(), uav.view(), kTick);
  EXPECT_FALSE(follower.status().holding);
  EXPECT_TRUE(follower.status().hold_reason.empty());
  EXPECT_NE(command.tether.length_rate, 0.0);
  // And it still gets there.
  const Flight flight = fly(follower, uav, 20000, RateLimits{});
  EXPECT_TRUE(flight.finished);
}

TEST(PathFollower, SyncsItsStackToEachWaypointsPlan) {
  const Vec3 reel = Vec3::Zero();
  const ContactPoint a{Vec3(1.0, 0.0, 1.0), 1};
  const ContactPoint b{Vec3(1.0, 1.0, 1.0), 2};
  const ContactPoint c{Vec3(0.0, 1.0, 1.0), 3};
  const std::vector<std::vector<ContactPoint>> stacks = {{}, {a}, {a, b}, {a}, {c}, {c, b}, {}};
  std::vector<PlannedWaypoint> path;
  for (std::size_t index = 0; index < stacks.size(); ++index) {
    ContactStack stack(reel);
    for (const ContactPoint& contact : stacks[index]) {
      stack.push(contact.point, contact.object);
    }
    // Alternating sides, so that a reading at one waypoint, read with the next one's stack,
    // is not already at the next one.
    const Vec3 offset(1.0, index % 2 == 0 ? 0.5 : -0.5, 0.5 + 0.1 * static_cast<double>(index));
    path.push_back(plan(stack, {stack.active().point + offset})[0]);
  }
  PathFollowerConfig config;
  config.localization = LocalizationModel::kStraight;
  config.require_view_on_target = false;
  // These stacks are bookkeeping, not wraps of real edges: the tether need not bend at them.
  config.check_wrap_side = false;
  PathFollower follower(path, Vec3(5.0, 0.0, 0.0), RateLimits{}, config);
  for (std::size_t index = 0; index < path.size(); ++index) {
    SCOPED_TRACE(index);
    ASSERT_EQ(follower.status().waypoint, index);
    const std::vector<ContactPoint>& planned = path[index].stack;
    ASSERT_EQ(follower.stack().entries().size(), planned.size());
    for (std::size_t entry = 0; entry < planned.size(); ++entry) {
      EXPECT_EQ(follower.stack().entries()[entry].point, planned[entry].point);
      EXPECT_EQ(follower.stack().entries()[entry].object, planned[entry].object);
      EXPECT_DOUBLE_EQ(follower.stack().entries()[entry].static_length,
                       planned[entry].static_length);
    }
    // The UAV exactly at this waypoint, its tether wrapped as planned there.
    ContactStack stack(reel);
    for (std::size_t entry = 1; entry < planned.size(); ++entry) {
      stack.push(planned[entry].point, planned[entry].object);
    }
    const TetherSplit split = split_tether(stack, path[index].position);
    follower.tick({split.commanded.length, split.commanded.elevation, split.commanded.azimuth},
                  ViewAngles{}, kTick);
    EXPECT_FALSE(follower.status().holding) << follower.status().hold_reason;
    EXPECT_EQ(follower.status().contact_count, follower.stack().contact_count());
  }
  EXPECT_TRUE(follower.status().finished);
}

TEST(PathFollower, ShortReadingLocalizesWithTheContactsItReaches) {
  // The plan's next waypoint wraps a far contact the tether has not reached yet.
  ContactStack wrapped(Vec3::Zero());
  wrapped.push(Vec3(4.0, 0.0, 0.0), 1);
  std::vector<PlannedWaypoint> path = plan(wrapped, {Vec3(5.0, 1.0, 1.0)});
  PathFollowerConfig config;
  config.localization = LocalizationModel::kStraight;
  PathFollower follower(path, Vec3(6.0, 0.0, 0.0), RateLimits{}, config);
  const Vec3 uav(1.0, 1.0, 1.0);  // 1.7 m of tether, the plan's static length is 4 m
  const TetherCoordinates from_reel = to_tether(uav);
  const FollowerCommand command =
      follower.tick({from_reel.length, from_reel.elevation, from_reel.azimuth}, {}, kTick);
  EXPECT_FALSE(follower.status().holding);
  EXPECT_TRUE(follower.status().estimate.isApprox(uav, 1e-12));
  EXPECT_GT(command.tether.length_rate, 0.0);  // pays out toward the planned length
}

// Contact feedback: the tether wrapped a vertical edge higher than planned (it slid there).
// With the edge known, the follower moves the contact to where a taut frictionless tether lies
// for the measured direction (equal slopes on both sides of the edge, unfolded) and localizes
// exactly; from the planned contact the estimate is off by the origin's shift.
TEST(PathFollower, ContactFeedbackReanchorsOnTheEdge) {
  const Vec3 reel = Vec3::Zero();
  const double slope = 0.5;  // rise per horizontal metre of the unfolded taut tether
  const Vec3 actual(1.0, 0.5, std::hypot(1.0, 0.5) * slope);
  const Vec3 uav = actual + Vec3(1.0, 0.7, std::hypot(1.0, 0.7) * slope);
  ContactStack planned(reel);
  planned.push({1.0, 0.5, 0.2}, 1);
  const std::vector<PlannedWaypoint> path = plan(planned, {uav});
  const TetherCoordinates free = to_tether(uav - actual);
  const TetherReading reading{actual.norm() + free.length, free.elevation, free.azimuth};
  PathFollowerConfig config;
  config.localization = LocalizationModel::kStraight;
  config.require_view_on_target = false;
  config.acceptance_radius = 0.0;
  PathFollower open_loop(path, uav, RateLimits{}, config);
  open_loop.tick(reading, {}, kTick);
  EXPECT_GT((open_loop.status().estimate - uav).norm(), 0.2);
  EXPECT_EQ(open_loop.status().contact_shift, 0.0);

  config.contact_feedback.edge = [](const ContactPoint& contact) -> std::optional<ContactEdge> {
    return ContactEdge{{contact.point.x(), contact.point.y(), 0.0},
                       {contact.point.x(), contact.point.y(), 3.0}};
  };
  PathFollower follower(path, uav, RateLimits{}, config);
  follower.tick(reading, {}, kTick);
  EXPECT_NEAR((follower.status().estimate - uav).norm(), 0.0, 1e-9);
  EXPECT_NEAR(follower.status().contact_shift, actual.z() - 0.2, 1e-9);
  EXPECT_NEAR((follower.anchored_stack().active().point - actual).norm(), 0.0, 1e-9);
  // The plan itself is kept: the next waypoint's stack is compared with it.
  EXPECT_EQ(follower.stack().active().point, planned.active().point);

  // Two contacts on parallel edges (a shaft's near and far edge): one straight unfolded line.
  const Vec3 far(1.0, 1.0, actual.z() + 0.5 * slope);
  const Vec3 end = far + Vec3(0.8, 0.6, 1.0 * slope);
  ContactStack two(reel);
  two.push({1.0, 0.5, 0.9}, 1);
  two.push({1.0, 1.0, 0.1}, 1);
  const TetherCoordinates last = to_tether(end - far);
  const TetherReading two_reading{actual.norm() + (far - actual).norm() + last.length,
                                  last.elevation, last.azimuth};
  PathFollower two_follower(plan(two, {end}), end, RateLimits{}, config);
  two_follower.tick(two_reading, {}, kTick);
  EXPECT_NEAR((two_follower.status().estimate - end).norm(), 0.0, 1e-6);
  EXPECT_NEAR((two_follower.anchored_stack().entries()[1].point - actual).norm(), 0.0, 1e-6);
}

// Every contact lies on a vertical edge from the floor to 3 m (a shaft's).
std::optional<ContactEdge> vertical_edge(const ContactPoint& point) {
  return ContactEdge{{point.point.x(), point.point.y(), 0.0},
                     {point.point.x(), point.point.y(), 3.0}};
}

// The plan wraps a vertical edge at waypoint 0; the tether wraps it only once the UAV crosses
// the plane through the reel and the edge. Before that the follower localizes (and flies) from
// the reel; after it, from the contact; with the check off it believes the plan throughout.
TEST(PathFollower, LocalizesWithTheContactsTheTetherWraps) {
  const Vec3 reel = Vec3::Zero();
  const Vec3 contact(2.0, 0.0, 1.0);
  ContactStack planned(reel);
  planned.push(contact, 1);
  const std::vector<PlannedWaypoint> path = plan(planned, {Vec3(3.0, 1.0, 1.0)});
  const Vec3 before(3.0, -0.5, 1.0);  // the straight line from the reel clears the edge
  // The tether bends around it, as a taut one lies (equal slopes on both sides of the edge,
  // so feedback leaves the contact where it is).
  const Vec3 after = contact + Vec3(1.0, 0.5, 0.5 * std::hypot(1.0, 0.5));
  const TetherCoordinates straight = to_tether(before);
  const TetherReading unwrapped{straight.length, straight.elevation, straight.azimuth};
  const TetherCoordinates free = to_tether(after - contact);
  const TetherReading wrapped{contact.norm() + free.length, free.elevation, free.azimuth};
  for (const bool edge_known : {false, true}) {
    SCOPED_TRACE(edge_known ? "edge known" : "no edge");
    PathFollowerConfig config;
    config.localization = LocalizationModel::kStraight;
    config.require_view_on_target = false;
    config.acceptance_radius = 0.0;
    if (edge_known) {
      config.contact_feedback.edge = vertical_edge;
    }
    PathFollower follower(path, Vec3(5.0, 0.0, 0.0), RateLimits{}, config);
    follower.tick(unwrapped, {}, kTick);
    EXPECT_EQ(follower.status().contact_count, 1U);
    EXPECT_EQ(follower.status().wrapped_count, 0U);
    EXPECT_LT((follower.status().estimate - before).norm(), 1e-9);
    follower.tick(wrapped, {}, kTick);
    EXPECT_EQ(follower.status().wrapped_count, 1U);
    EXPECT_LT((follower.status().estimate - after).norm(), 1e-6);
    // Back across (the tether released): from the reel again.
    follower.tick(unwrapped, {}, kTick);
    EXPECT_EQ(follower.status().wrapped_count, 0U);

    config.check_wrap_side = false;
    PathFollower trusting(path, Vec3(5.0, 0.0, 0.0), RateLimits{}, config);
    trusting.tick(unwrapped, {}, kTick);
    EXPECT_EQ(trusting.status().wrapped_count, 1U);
    EXPECT_GT((trusting.status().estimate - before).norm(), 0.1);
  }
}

// The tether's own hysteresis, and a contact the plan let go: the follower keeps a wrapped
// contact until the free segment is back past straight by release_side, keeps it after the
// plan's pop while the tether still wraps it, and takes it again when the UAV crosses back.
TEST(PathFollower, KeepsAndRetakesContactsThePlanLetGo) {
  const Vec3 reel = Vec3::Zero();
  const Vec3 contact(2.0, 0.0, 1.0);
  ContactStack wrapped_stack(reel);
  wrapped_stack.push(contact, 1);
  const Vec3 after = contact + Vec3(1.0, 0.5, 0.5 * std::hypot(1.0, 0.5));
  std::vector<PlannedWaypoint> path = plan(wrapped_stack, {after});
  path.push_back(plan(ContactStack(reel), {Vec3(1.0, -1.0, 1.0)})[0]);  // the plan pops
  const auto reading_at = [&](const Vec3& uav, bool around) {
    const Vec3 anchor = around ? contact : reel;
    const TetherCoordinates free = to_tether(uav - anchor);
    return TetherReading{(around ? contact.norm() : 0.0) + free.length, free.elevation,
                         free.azimuth};
  };
  // Straight from the reel, just past the wrap plane (y = 0 through the reel and the vertical
  // edge) on the unwrapped side: about 1 degree, within the 3 degree release.
  const Vec3 barely(3.0, -0.05, 1.5);
  const Vec3 clearly(3.0, -0.5, 1.5);
  PathFollowerConfig config;
  config.localization = LocalizationModel::kStraight;
  config.require_view_on_target = false;
  config.acceptance_radius = 0.01;
  config.contact_feedback.edge = vertical_edge;
  PathFollower follower(path, Vec3(5.0, 0.0, 0.0), RateLimits{}, config);
  follower.tick(reading_at(after, true), {}, kTick);  // reaches waypoint 0, wrapped
  ASSERT_EQ(follower.status().waypoint, 1U);
  EXPECT_EQ(follower.status().contact_count, 0U);  // the plan has let the contact go
  follower.tick(reading_at(after, true), {}, kTick);
  EXPECT_EQ(follower.status().wrapped_count, 1U);  // the tether has not
  EXPECT_LT((follower.status().estimate - after).norm(), 1e-6);
  follower.tick(reading_at(barely, false), {}, kTick);
  EXPECT_EQ(follower.status().wrapped_count, 1U);  // within the release hysteresis
  follower.tick(reading_at(clearly, false), {}, kTick);
  EXPECT_EQ(follower.status().wrapped_count, 0U);
  EXPECT_LT((follower.status().estimate - clearly).norm(), 1e-9);
  follower.tick(reading_at(barely, false), {}, kTick);
  EXPECT_EQ(follower.status().wrapped_count, 0U);  // released: back on the wrap side needed
  follower.tick(reading_at(after, true), {}, kTick);
  EXPECT_EQ(follower.status().wrapped_count, 1U);  // wrapped again
  EXPECT_LT((follower.status().estimate - after).norm(), 1e-6);
}

// A wrapped contact on a column 1 m tall: the tether slides off the top of the edge once the
// UAV climbs well above it, and runs straight from the reel once the UAV comes back short of
// the edge, both times still on the wrapped side of the plane through the reel and the edge.
// The follower lets the contact go then, and localizes from the reel again.
TEST(PathFollower, ReleasesAContactTheTetherSlidesOffOrComesBackShortOf) {
  const Vec3 reel = Vec3::Zero();
  const Vec3 contact(2.0, 0.0, 0.8);
  ContactStack planned(reel);
  planned.push(contact, 1);
  // Bent round the edge with equal slopes on both sides, as a taut tether lies.
  const double slope = contact.z() / 2.0;
  const Vec3 behind = contact + Vec3(1.0, 0.5, slope * std::hypot(1.0, 0.5));
  const std::vector<PlannedWaypoint> path = plan(planned, {behind});
  const auto reading_at = [&](const Vec3& uav, bool around) {
    const Vec3 anchor = around ? contact : reel;
    const TetherCoordinates free = to_tether(uav - anchor);
    return TetherReading{(around ? contact.norm() : 0.0) + free.length, free.elevation,
                         free.azimuth};
  };
  PathFollowerConfig config;
  config.localization = LocalizationModel::kStraight;
  config.require_view_on_target = false;
  config.acceptance_radius = 0.0;
  config.contact_feedback.edge = [](const ContactPoint& point) -> std::optional<ContactEdge> {
    return ContactEdge{{point.point.x(), point.point.y(), 0.0},
                       {point.point.x(), point.point.y(), 1.0}};
  };
  const Vec3 over_the_top(3.0, 0.5, 3.0);  // the line from the reel passes x = 2 at 2 m
  const Vec3 short_of_it(1.0, 0.3, 0.6);   // nearer the reel than the edge
  for (const Vec3& straight : {over_the_top, short_of_it}) {
    SCOPED_TRACE(straight.transpose());
    PathFollower follower(path, Vec3(5.0, 0.0, 0.0), RateLimits{}, config);
    follower.tick(reading_at(behind, true), {}, kTick);
    ASSERT_EQ(follower.status().wrapped_count, 1U);
    EXPECT_LT((follower.status().estimate - behind).norm(), 1e-6);
    follower.tick(reading_at(straight, false), {}, kTick);
    EXPECT_EQ(follower.status().wrapped_count, 0U);
    EXPECT_LT((follower.status().estimate - straight).norm(), 1e-9);
  }
}

// An edge the plan runs the tether 2 cm past (a wander contact): the tether wraps it once the
// UAV wanders across, and with the lookup the follower localizes from it; without, from the
// planned contact below it.
TEST(PathFollower, LocalizesFromAWanderContactTheTetherWraps) {
  // All in the plane z = 1, so contact feedback leaves the contacts where they are.
  const Vec3 reel(0.0, 0.0, 1.0);
  const Vec3 planned_contact(2.0, 0.0, 1.0);
  ContactStack planned(reel);
  planned.push(planned_contact, 1);
  const Vec3 waypoint(3.0, 0.5, 1.0);
  const std::vector<PlannedWaypoint> path = plan(planned, {waypoint});
  const Vec3 edge_point(2.5, 0.27, 1.0);  // 2 cm off the free segment, on its +y side
  const Vec3 toward = Vec3(-0.5, 1.0, 0.0).normalized();
  // Wrapped there: bent 20 degrees round it, toward +y.
  const Vec3 across = edge_point + 0.6 * Vec3(0.664, 0.748, 0.0);
  const double static_at_edge = 2.0 + (edge_point - planned_contact).norm();
  const TetherCoordinates past = to_tether(across - edge_point);
  const TetherReading wrapped_twice{static_at_edge + past.length, past.elevation, past.azimuth};
  const TetherCoordinates short_of = to_tether(waypoint - planned_contact);
  const TetherReading wrapped_once{2.0 + short_of.length, short_of.elevation, short_of.azimuth};
  PathFollowerConfig config;
  config.localization = LocalizationModel::kStraight;
  config.require_view_on_target = false;
  config.acceptance_radius = 0.0;
  config.contact_feedback.edge = vertical_edge;
  config.wander_contact = [&](const PlannedWaypoint&) -> std::optional<WanderContact> {
    return WanderContact{edge_point, 1, toward, 0.02};
  };
  PathFollower follower(path, Vec3(5.0, 0.0, 0.0), RateLimits{}, config);
  follower.tick(wrapped_once, {}, kTick);
  EXPECT_EQ(follower.status().contact_count, 1U);
  EXPECT_EQ(follower.status().wrapped_count, 1U);
  EXPECT_LT((follower.status().estimate - waypoint).norm(), 1e-9);
  follower.tick(wrapped_twice, {}, kTick);
  EXPECT_EQ(follower.status().contact_count, 1U);  // the plan's stack is unchanged
  EXPECT_EQ(follower.status().wrapped_count, 2U);
  EXPECT_LT((follower.status().estimate - across).norm(), 1e-6);
  // Back at the waypoint, 1.8 degrees short of the edge's plane: within the release
  // hysteresis. Clearly back: released.
  follower.tick(wrapped_once, {}, kTick);
  EXPECT_EQ(follower.status().wrapped_count, 2U);
  const Vec3 clearly = planned_contact + Vec3(1.0, 0.3, 0.0);
  const TetherCoordinates clear_of = to_tether(clearly - planned_contact);
  follower.tick({2.0 + clear_of.length, clear_of.elevation, clear_of.azimuth}, {}, kTick);
  EXPECT_EQ(follower.status().wrapped_count, 1U);
  EXPECT_LT((follower.status().estimate - clearly).norm(), 1e-9);

  config.wander_contact = nullptr;
  PathFollower unaware(path, Vec3(5.0, 0.0, 0.0), RateLimits{}, config);
  unaware.tick(wrapped_twice, {}, kTick);
  EXPECT_EQ(unaware.status().wrapped_count, 1U);
  EXPECT_GT((unaware.status().estimate - across).norm(), 0.05);
}

TEST(PathFollower, BadConstruction) {
  EXPECT_THROW(PathFollower({}, Vec3::Zero(), RateLimits{}), std::invalid_argument);
  PlannedWaypoint no_stack;
  EXPECT_THROW(PathFollower({no_stack}, Vec3::Zero(), RateLimits{}), std::invalid_argument);
  std::vector<PlannedWaypoint> path = plan(ContactStack(Vec3::Zero()), {Vec3(1, 0, 1)});
  EXPECT_THROW(PathFollower(path, Vec3(kNaN, 0, 0), RateLimits{}), std::invalid_argument);
  RateLimits negative;
  negative.yaw = -0.1;
  EXPECT_THROW(PathFollower(path, Vec3::Zero(), negative), std::invalid_argument);
  negative = RateLimits{};
  negative.length = -0.1;
  EXPECT_THROW(PathFollower(path, Vec3::Zero(), negative), std::invalid_argument);
  path[0].position.x() = kNaN;
  EXPECT_THROW(PathFollower(path, Vec3::Zero(), RateLimits{}), std::invalid_argument);
}

}  // namespace
}  // namespace tava
