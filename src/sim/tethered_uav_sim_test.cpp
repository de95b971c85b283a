#include "tava/sim/tethered_uav_sim.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/test_constants.hpp"
#include "sim/sim_test_support.hpp"
#include "sim/sim_tether.hpp"
#include "tava/map/primitives.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava {
namespace {

using test_support::fly_to;

using test_support::kPi;

struct World {
  Scenario scenario;
  VoxelMap map;
  Vec3 reel() const { return scenario.ugv.reel_position(); }
};

const World& iros_column() {
  static const World world = [] {
    World loaded;
    loaded.scenario = load_scenario(std::string(TAVA_SOURCE_DIR) + "/scenarios/iros-column.yaml");
    loaded.map = build_map(loaded.scenario);
    return loaded;
  }();
  return world;
}

// The iros-column volume with the shaft replaced by one the tether must not touch.
const VoxelMap& forbidden_column() {
  static const VoxelMap map = [] {
    const World& world = iros_column();
    VoxelMap copy(world.map.geometry());
    const ObjectId floor = copy.add_object({"floor", {140, 140, 140}, false});
    rasterize(GroundPrimitive{0.0}, floor, copy);
    const ObjectId glass = copy.add_object({"glass-column", {100, 200, 255}, false});
    rasterize(BoxPrimitive{{1.65, 1.65, 1.485}, {0.33, 0.33, 2.97}, 0.0}, glass, copy);
    return copy;
  }();
  return map;
}

// A calm, exact vehicle: no wander, no sensor noise (geometry tests).
SimConfig calm_config() {
  SimConfig config;
  config.hover_wander = 0.0;
  config.length_noise = 0.0;
  config.angle_noise = 0.0;
  config.attitude_noise = 0.0;
  return config;
}

// The sphere of the UAV these tests fly, metres: the shaft's numbers below follow from it.
constexpr double kUavRadius = 0.3;

TetheredUavSim make_sim(const VoxelMap& map, const SimConfig& config, double max_length = 10.0) {
  return TetheredUavSim(map, iros_column().reel(), kUavRadius, max_length, RateLimits{}, config);
}

std::size_t count(const TetheredUavSim& sim, SimEvent::Kind kind) {
  return static_cast<std::size_t>(
      std::count_if(sim.events().begin(), sim.events().end(),
                    [kind](const SimEvent& event) { return event.kind == kind; }));
}

const SimEvent* first(const TetheredUavSim& sim, SimEvent::Kind kind) {
  for (const SimEvent& event : sim.events()) {
    if (event.kind == kind) return &event;
  }
  return nullptr;
}

// Hover -> beside the shaft -> behind it, then back (the shaft spans x, y in [1.485, 1.815]).
const std::vector<Vec3> kBehindTheShaft = {
    {1.0, 2.5, 1.2}, {1.65, 2.55, 1.2}, {2.5, 2.5, 1.2}, {2.8, 1.65, 1.2}};
const std::vector<Vec3> kBackBeside = {{2.5, 2.5, 1.2}, {1.65, 2.55, 1.2}, {1.0, 2.5, 1.2}};

void fly_path(TetheredUavSim& sim, const std::vector<Vec3>& path) {
  for (const Vec3& waypoint : path) {
    ASSERT_TRUE(fly_to(sim, waypoint, 0.01, 60.0)) << waypoint.transpose();
  }
}

// Hover stability: with no commands the UAV stays within 0.2-0.4 m of where it holds (95th
// percentile of the distance from its mean), the Fotokite's published hover stability
// ([Xiao2018loc: reported results]: localization errors under 0.4 m are the vehicle's own hover
// stability).
TEST(TetheredUavSim, HoverWanderMatchesThePublishedStability) {
  for (const std::uint64_t seed : {1, 2, 3, 4}) {
    SimConfig config;
    config.seed = seed;
    TetheredUavSim sim = make_sim(iros_column().map, config);
    ASSERT_TRUE(test_support::take_off(sim));
    const Vec3 hold = sim.tether_polyline().front() + Vec3(0.0, 0.0, config.take_off_height);
    std::vector<Vec3> positions;
    while (sim.time() < 130.0) {
      sim.advance();
      positions.push_back(sim.true_position());
    }
    Vec3 mean = Vec3::Zero();
    for (const Vec3& position : positions) mean += position;
    mean /= static_cast<double>(positions.size());
    std::vector<double> distances;
    distances.reserve(positions.size());
    for (const Vec3& position : positions) distances.push_back((position - mean).norm());
    std::sort(distances.begin(), distances.end());
    const double percentile95 = distances[distances.size() * 95 / 100];
    EXPECT_GE(percentile95, 0.2) << "seed " << seed;
    EXPECT_LE(percentile95, 0.4) << "seed " << seed;
    EXPECT_LT((mean - hold).norm(), 0.15) << "seed " << seed;  // no drift without commands
    EXPECT_EQ(count(sim, SimEvent::Kind::kCollision), 0U);
    EXPECT_TRUE(sim.tether_contacts().empty());
  }
}

std::vector<Telemetry> scripted_flight(std::uint64_t seed) {
  SimConfig config;
  config.seed = seed;
  config.gust_rate = 0.2;
  TetheredUavSim sim = make_sim(iros_column().map, config);
  std::vector<Telemetry> samples;
  sim.take_off();
  for (int tick = 0; tick < 600; ++tick) {
    if (tick == 100) sim.send({0.2, -0.1, 0.15, 0.3, -0.2});
    if (tick == 300) sim.send({-0.1, 0.05, -0.1, -0.3, 0.1});
    samples.push_back(test_support::next_sample(sim));
  }
  return samples;
}

TEST(TetheredUavSim, SameSeedSameTelemetryOtherSeedOther) {
  const std::vector<Telemetry> first_run = scripted_flight(7);
  const std::vector<Telemetry> second_run = scripted_flight(7);
  const std::vector<Telemetry> other_run = scripted_flight(8);
  ASSERT_EQ(first_run.size(), second_run.size());
  bool differs = false;
  for (std::size_t index = 0; index < first_run.size(); ++index) {
    const Telemetry& a = first_run[index];
    const Telemetry& b = second_run[index];
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.arc_length, b.arc_length);
    EXPECT_EQ(a.elevation, b.elevation);
    EXPECT_EQ(a.azimuth, b.azimuth);
    EXPECT_EQ(a.attitude.coeffs(), b.attitude.coeffs());
    EXPECT_EQ(a.gimbal_pitch, b.gimbal_pitch);
    EXPECT_EQ(a.state, b.state);
    differs = differs || a.arc_length != other_run[index].arc_length ||
              a.elevation != other_run[index].elevation;
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(first_run.back().state, FlightState::kFlying);
}

TEST(TetheredUavSim, TakeOffHoverLandAndMotorStop) {
  const SimConfig config = calm_config();
  TetheredUavSim sim = make_sim(iros_column().map, config);
  const Vec3 reel = iros_column().reel();
  EXPECT_EQ(sim.state(), FlightState::kPerched);
  // Perched: rate commands are checked but do nothing; land() does nothing.
  sim.send({0.4, 0.2, 0.1, 0.3, 0.2});
  sim.land();
  for (int tick = 0; tick < 20; ++tick) sim.advance();
  EXPECT_EQ(sim.state(), FlightState::kPerched);
  EXPECT_EQ(sim.true_position(), reel);
  EXPECT_NEAR(sim.tether_arc_length(), 0.0, 1e-12);

  const double start = sim.time();
  sim.take_off();
  EXPECT_EQ(sim.state(), FlightState::kTakingOff);
  Telemetry telemetry;
  while (sim.state() == FlightState::kTakingOff) {
    telemetry = test_support::next_sample(sim);
    EXPECT_NEAR(sim.true_position().head<2>().norm(), reel.head<2>().norm(), 1e-12);
  }
  EXPECT_EQ(telemetry.state, FlightState::kFlying);
  const SimEvent* done = first(sim, SimEvent::Kind::kTakeOffDone);
  ASSERT_NE(done, nullptr);
  EXPECT_NEAR(done->time - start, config.take_off_height / config.climb_speed,
              config.telemetry_period);
  EXPECT_LT((sim.true_position() - (reel + Vec3(0, 0, config.take_off_height))).norm(), 1e-9);
  EXPECT_NEAR(telemetry.arc_length, config.take_off_height, 1e-9);
  EXPECT_NEAR(telemetry.elevation, kPi / 2, 1e-9);
  sim.take_off();  // ignored while flying
  EXPECT_EQ(sim.state(), FlightState::kFlying);

  ASSERT_TRUE(fly_to(sim, {0.9, 1.2, 1.3}, 0.01, 30.0));
  const double out = sim.tether_arc_length();
  EXPECT_GT(out, 1.2);
  sim.land();
  EXPECT_EQ(sim.state(), FlightState::kLanding);
  const double landing_start = sim.time();
  sim.send({0.5, 0.0, 0.0, 0.0, 0.0});  // ignored while landing
  while (sim.state() == FlightState::kLanding && sim.time() < landing_start + 60.0) {
    const double before = sim.tether_arc_length();
    sim.advance();
    EXPECT_LE(sim.tether_arc_length(), before + 1e-9);
  }
  EXPECT_EQ(sim.state(), FlightState::kPerched);
  ASSERT_NE(first(sim, SimEvent::Kind::kLanded), nullptr);
  // Reeled straight in at the climb speed: the chord's length in about chord / speed.
  EXPECT_NEAR(first(sim, SimEvent::Kind::kLanded)->time - landing_start,
              (Vec3(0.9, 1.2, 1.3) - reel).norm() / config.climb_speed, 0.1);
  EXPECT_EQ(sim.true_position(), reel);
  EXPECT_EQ(count(sim, SimEvent::Kind::kCollision), 0U);

  // Take off again, then stop the motors: the UAV drops onto the floor and stays there.
  ASSERT_TRUE(test_support::take_off(sim));
  ASSERT_TRUE(fly_to(sim, {1.0, 1.0, 1.5}, 0.01, 30.0));
  const Vec3 stopped_at = sim.true_position();
  sim.motor_stop();
  EXPECT_EQ(sim.state(), FlightState::kMotorsStopped);
  for (int tick = 0; tick < 40; ++tick) telemetry = test_support::next_sample(sim);
  EXPECT_EQ(telemetry.state, FlightState::kMotorsStopped);
  const double floor_top = 0.0;
  EXPECT_NEAR(sim.true_position().z(), floor_top + kUavRadius + config.contact_offset, 1e-9);
  EXPECT_EQ(sim.true_position().head<2>(), stopped_at.head<2>());  // straight down
  sim.take_off();
  sim.land();
  sim.send({0.1, 0.1, 0.1, 0.1, 0.1});
  for (int tick = 0; tick < 20; ++tick) sim.advance();
  EXPECT_EQ(sim.state(), FlightState::kMotorsStopped);
  EXPECT_EQ(count(sim, SimEvent::Kind::kCollision), 0U);
}

TEST(TetheredUavSim, BadCommandsAreRejected) {
  TetheredUavSim sim = make_sim(iros_column().map, calm_config());
  ASSERT_TRUE(test_support::take_off(sim));
  const Vec3 before = sim.true_position();
  VehicleCommand command;
  command.elevation_rate = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sim.send(command), CommandError);
  command = {};
  command.length_rate = 0.6;  // the limit is 0.5 m/s
  EXPECT_THROW(sim.send(command), CommandError);
  command = {};
  command.gimbal_rate = -std::numeric_limits<double>::infinity();
  EXPECT_THROW(sim.send(command), CommandError);
  // A rejected command changes nothing: the vehicle still holds.
  for (int tick = 0; tick < 20; ++tick) sim.advance();
  EXPECT_LT((sim.true_position() - before).norm(), 1e-12);
}

TEST(TetheredUavSim, RateCommandsActInTetherCoordinates) {
  SimConfig config = calm_config();
  TetheredUavSim sim = make_sim(iros_column().map, config);
  ASSERT_TRUE(test_support::take_off(sim));
  ASSERT_TRUE(fly_to(sim, {0.9, 1.2, 1.0}, 0.001, 30.0));
  const Vec3 reel = iros_column().reel();
  const TetherCoordinates start = to_tether(sim.true_position() - reel);
  // Azimuth only: length and elevation hold; after the lag, the azimuth turns at the rate.
  sim.send({0.0, 0.0, 0.1, 0.2, -0.1});
  for (int tick = 0; tick < 100; ++tick) sim.advance();  // 5 s
  const TetherCoordinates after = to_tether(sim.true_position() - reel);
  EXPECT_NEAR(after.length, start.length, 2e-3);
  EXPECT_NEAR(after.elevation, start.elevation, 2e-3);
  const double lagged_seconds = 5.0 - config.response_time * (1.0 - std::exp(-5.0 / 0.3));
  EXPECT_NEAR(after.azimuth - start.azimuth, 0.1 * lagged_seconds, 2e-3);
  const Telemetry telemetry = test_support::next_sample(sim);
  EXPECT_NEAR(yaw_of(telemetry.attitude), 0.2 * (lagged_seconds + 0.05), 5e-3);
  EXPECT_NEAR(telemetry.gimbal_pitch, -0.1 * (lagged_seconds + 0.05), 5e-3);
  // The lean balances the tether: the body's up axis tilts away from the reel.
  const Vec3 up = telemetry.attitude * Vec3::UnitZ();
  const Vec3 away = sim.true_position() - reel;
  EXPECT_GT(up.head<2>().dot(away.head<2>()), 0.0);
  EXPECT_LT(std::acos(up.z()), 0.1);
}

// The sag: read as a straight tether (the arc along the sensed tangent), the UAV is placed too
// high, and more so the longer the tether ([Xiao2018loc: reported results]).
TEST(TetheredUavSim, StraightReadingIsHighAndWorsensWithLength) {
  TetheredUavSim sim = make_sim(iros_column().map, calm_config());
  ASSERT_TRUE(test_support::take_off(sim));
  const Vec3 reel = iros_column().reel();
  double previous_error = 0.0;
  // Along azimuth -45 degrees, 30 degrees up, away from the shaft.
  for (double length = 0.75; length <= 2.01; length += 0.25) {
    const Vec3 target =
        reel + length * Vec3(std::cos(kPi / 6) * std::cos(-kPi / 4),
                             std::cos(kPi / 6) * std::sin(-kPi / 4), std::sin(kPi / 6));
    ASSERT_TRUE(fly_to(sim, target, 0.001, 60.0));
    const Telemetry telemetry = test_support::next_sample(sim);
    const Vec3 straight =
        reel +
        telemetry.arc_length * Vec3(std::cos(telemetry.elevation) * std::cos(telemetry.azimuth),
                                    std::cos(telemetry.elevation) * std::sin(telemetry.azimuth),
                                    std::sin(telemetry.elevation));
    const Vec3 truth = sim.true_position();
    EXPECT_GT(straight.z(), truth.z()) << length;
    EXPECT_GT(telemetry.arc_length, (truth - reel).norm()) << length;
    EXPECT_NEAR(telemetry.azimuth, -kPi / 4, 0.01) << length;
    const double error = (straight - truth).norm();
    EXPECT_GT(error, previous_error) << length;
    previous_error = error;
  }
}

// [Xiao2018plan: reported results]: flying behind the cardboard shaft, the tether wraps its
// vertical edges; coming back, it unwraps.
void check_wrap_and_release(bool slip) {
  SimConfig config = calm_config();
  config.contact_slip = slip;
  TetheredUavSim sim = make_sim(iros_column().map, config);
  ASSERT_TRUE(test_support::take_off(sim));
  fly_path(sim, kBehindTheShaft);
  for (int tick = 0; tick < 100; ++tick) sim.advance();  // let contacts settle
  const std::vector<SimContact>& contacts = sim.tether_contacts();
  ASSERT_EQ(contacts.size(), 2U);
  const ObjectId shaft = contacts[0].object;
  EXPECT_EQ(iros_column().map.object(shaft).name, "cardboard-shaft");
  // First the shaft's near-left edge (largest azimuth seen from the reel), then the far-left.
  const double diagonal = config.contact_offset / std::sqrt(2.0);
  EXPECT_NEAR(contacts[0].point.x(), 1.485 - diagonal, 1e-4);
  EXPECT_NEAR(contacts[0].point.y(), 1.815 + diagonal, 1e-4);
  EXPECT_NEAR(contacts[1].point.x(), 1.815 + diagonal, 1e-4);
  EXPECT_NEAR(contacts[1].point.y(), 1.815 + diagonal, 1e-4);
  for (const SimContact& contact : contacts) {
    EXPECT_GT(contact.point.z(), 0.15);
    EXPECT_LT(contact.point.z(), 1.2);
  }
  EXPECT_EQ(count(sim, SimEvent::Kind::kContactFormed), 2U);
  EXPECT_EQ(first(sim, SimEvent::Kind::kContactFormed)->object, "cardboard-shaft");
  EXPECT_EQ(count(sim, SimEvent::Kind::kForbiddenContact), 0U);
  EXPECT_EQ(count(sim, SimEvent::Kind::kCollision), 0U);
  // The arc is the static polyline plus the free arc, longer than the straight-through chord.
  const std::vector<Vec3> polyline = sim.tether_polyline();
  double chords = 0.0;
  for (std::size_t index = 1; index < polyline.size(); ++index) {
    chords += (polyline[index] - polyline[index - 1]).norm();
  }
  EXPECT_GT(sim.tether_arc_length(), chords);
  EXPECT_LT(sim.tether_arc_length(), chords + 0.05);
  if (slip) {
    // Slid to the shortest path over the edges: each contact's height minimizes its two
    // segments' length.
    for (std::size_t index = 0; index < contacts.size(); ++index) {
      EXPECT_NEAR(contacts[index].point.z(),
                  sim_detail::shortest_along_axis(polyline[index], polyline[index + 1],
                                                  polyline[index + 2], 2),
                  1e-3);
    }
  }
  fly_path(sim, kBackBeside);
  EXPECT_TRUE(sim.tether_contacts().empty());
  EXPECT_EQ(count(sim, SimEvent::Kind::kContactReleased), 2U);
  EXPECT_EQ(count(sim, SimEvent::Kind::kContactFormed), 2U);
}

TEST(TetheredUavSim, TetherWrapsTheShaftsVerticalEdgesAndUnwraps) { check_wrap_and_release(true); }

TEST(TetheredUavSim, WithoutSlipContactsStayWhereTheyFormed) { check_wrap_and_release(false); }

// Hovering with the default wander on the line through the reel and the shaft's near-left
// edge, the tether touches and leaves the edge as the UAV wanders across it. The release
// hysteresis (release_angle and min_wrap_time) keeps that to about ten contacts a minute.
std::size_t contacts_formed_hovering_on_the_wrap_line(double min_wrap_time, std::uint64_t seed) {
  SimConfig config;
  config.seed = seed;
  config.min_wrap_time = min_wrap_time;
  TetheredUavSim sim = make_sim(iros_column().map, config);
  EXPECT_TRUE(test_support::take_off(sim));
  EXPECT_TRUE(fly_to(sim, {1.0, 2.5, 1.2}, 0.2, 60.0));
  EXPECT_TRUE(fly_to(sim, {2.5, 2.5, 1.2}, 0.2, 60.0));
  // Reel (0.33, 1.65) -> edge (1.485, 1.815), extended to x = 2.5.
  const Vec3 on_line(2.5, 1.65 + (2.5 - 0.33) * 0.165 / 1.155, 1.2);
  EXPECT_TRUE(fly_to(sim, on_line, 0.2, 60.0));
  const std::size_t before = count(sim, SimEvent::Kind::kContactFormed);
  for (double end = sim.time() + 60.0; sim.time() < end;) {
    sim.send(test_support::chase(sim, on_line));
    sim.advance();
  }
  EXPECT_EQ(count(sim, SimEvent::Kind::kCollision), 0U);
  return count(sim, SimEvent::Kind::kContactFormed) - before;
}

TEST(TetheredUavSim, HoveringOnAWrapLineFormsFewContacts) {
  std::size_t with_hysteresis = 0;
  std::size_t without = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    with_hysteresis += contacts_formed_hovering_on_the_wrap_line(SimConfig{}.min_wrap_time, seed);
    without += contacts_formed_hovering_on_the_wrap_line(0.0, seed);
  }
  std::printf("contacts formed in 3 x 60 s on the wrap line: %zu (min_wrap_time 0: %zu)\n",
              with_hysteresis, without);
  EXPECT_LE(with_hysteresis, 3U * 12U);  // 31 measured, bending about the edge
  EXPECT_LE(with_hysteresis, without);
}

TEST(TetheredUavSim, WrappingAForbiddenObjectIsReported) {
  TetheredUavSim sim = make_sim(forbidden_column(), calm_config());
  ASSERT_TRUE(test_support::take_off(sim));
  fly_path(sim, kBehindTheShaft);
  EXPECT_EQ(count(sim, SimEvent::Kind::kForbiddenContact), 2U);
  EXPECT_EQ(first(sim, SimEvent::Kind::kForbiddenContact)->object, "glass-column");
  EXPECT_EQ(count(sim, SimEvent::Kind::kContactFormed), 2U);
}

TEST(TetheredUavSim, FlyingIntoTheShaftIsOneCollisionPerContact) {
  TetheredUavSim sim = make_sim(iros_column().map, calm_config());
  ASSERT_TRUE(test_support::take_off(sim));
  // The shaft's face is at x = 1.485; a 0.3 m sphere touches it once its centre passes 1.185.
  ASSERT_TRUE(fly_to(sim, {1.1, 1.65, 1.15}, 0.005, 30.0));
  EXPECT_EQ(count(sim, SimEvent::Kind::kCollision), 0U);
  ASSERT_TRUE(fly_to(sim, {1.3, 1.65, 1.15}, 0.005, 30.0));
  for (int tick = 0; tick < 40; ++tick) sim.advance();
  ASSERT_EQ(count(sim, SimEvent::Kind::kCollision), 1U);
  const SimEvent* collision = first(sim, SimEvent::Kind::kCollision);
  EXPECT_EQ(collision->object, "cardboard-shaft");
  EXPECT_GT(collision->position.x(), 1.185);
  EXPECT_LT(collision->position.x(), 1.195);
  EXPECT_EQ(sim.state(), FlightState::kFlying);  // it keeps flying
  ASSERT_TRUE(fly_to(sim, {1.0, 1.65, 1.15}, 0.005, 30.0));
  ASSERT_TRUE(fly_to(sim, {1.25, 1.65, 1.15}, 0.005, 30.0));
  EXPECT_EQ(count(sim, SimEvent::Kind::kCollision), 2U);
}

TEST(TetheredUavSim, TheReelsLengthHoldsTheUavBack) {
  const double max_length = 1.6;
  TetheredUavSim sim = make_sim(iros_column().map, calm_config(), max_length);
  ASSERT_TRUE(test_support::take_off(sim));
  const Vec3 reel = iros_column().reel();
  EXPECT_FALSE(fly_to(sim, {1.0, 0.6, 1.4}, 0.01, 20.0));  // 1.6 m of chord and more: too far
  EXPECT_EQ(count(sim, SimEvent::Kind::kTetherAtMaxLength), 1U);
  EXPECT_LE(sim.tether_arc_length(), max_length + 1e-9);
  EXPECT_GT(sim.tether_arc_length(), max_length - 0.01);
  // Pressing on outward does not pay out more, and does not make a new episode.
  sim.send({0.5, 0.0, 0.0, 0.0, 0.0});
  for (int tick = 0; tick < 100; ++tick) {
    sim.advance();
    EXPECT_LE(sim.tether_arc_length(), max_length + 1e-9);
  }
  EXPECT_EQ(count(sim, SimEvent::Kind::kTetherAtMaxLength), 1U);
  EXPECT_LT((sim.true_position() - reel).norm(), max_length);
  // Back in, then out again: a second episode.
  ASSERT_TRUE(fly_to(sim, {0.6, 1.4, 1.0}, 0.01, 30.0));
  EXPECT_FALSE(fly_to(sim, {1.0, 0.6, 1.4}, 0.01, 20.0));
  EXPECT_EQ(count(sim, SimEvent::Kind::kTetherAtMaxLength), 2U);
}

TEST(TetheredUavSim, EventKindsHaveNames) {
  EXPECT_STREQ(to_string(SimEvent::Kind::kCollision), "collision");
  EXPECT_STREQ(to_string(SimEvent::Kind::kTetherAtMaxLength), "tether_at_max_length");
  EXPECT_STREQ(to_string(SimEvent::Kind::kForbiddenContact), "forbidden_contact");
  EXPECT_STREQ(to_string(SimEvent::Kind::kContactFormed), "contact_formed");
  EXPECT_STREQ(to_string(SimEvent::Kind::kContactReleased), "contact_released");
  EXPECT_STREQ(to_string(SimEvent::Kind::kTakeOffDone), "take_off_done");
  EXPECT_STREQ(to_string(SimEvent::Kind::kLanded), "landed");
}

TEST(TetheredUavSim, RejectsBadConfiguration) {
  const VoxelMap& map = iros_column().map;
  const Vec3 reel = iros_column().reel();
  SimConfig config;
  config.time_step = 0.0;
  EXPECT_THROW(TetheredUavSim(map, reel, 0.3, 10.0, RateLimits{}, config), std::invalid_argument);
  config = {};
  config.telemetry_period = 0.033;  // not a whole number of 5 ms steps
  EXPECT_THROW(TetheredUavSim(map, reel, 0.3, 10.0, RateLimits{}, config), std::invalid_argument);
  config = {};
  config.horizontal_tension = -1.0;
  EXPECT_THROW(TetheredUavSim(map, reel, 0.3, 10.0, RateLimits{}, config), std::invalid_argument);
  config = {};
  config.wander_time = 0.0;
  EXPECT_THROW(TetheredUavSim(map, reel, 0.3, 10.0, RateLimits{}, config), std::invalid_argument);
  EXPECT_THROW(TetheredUavSim(map, reel, -0.1, 10.0, RateLimits{}, SimConfig{}),
               std::invalid_argument);
  EXPECT_THROW(TetheredUavSim(map, reel, 0.3, 0.0, RateLimits{}, SimConfig{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace tava
