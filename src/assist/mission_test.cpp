#include "tava/assist/mission.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "assist/mission_test_support.hpp"
#include "tava/assist/stepped_flight.hpp"
#include "tava/core/error.hpp"
#include "tava/map/primitives.hpp"
#include "tava/sim/fault_injection.hpp"
#include "tava/sim/tethered_uav_sim.hpp"

namespace tava {
namespace {

using test_support::FixedRoutes;
using test_support::Flight;
using test_support::kReel;

// Flies `tasks` in simulated time.
MissionReport fly(SteppedVehicle& vehicle, MissionPlanner& planner, const MissionConfig& config,
                  const std::vector<std::string>& tasks, const MissionObserver& observer = {}) {
  MissionExecutive mission(vehicle.limits(), vehicle.telemetry_period(), config, tasks);
  return fly_mission(vehicle, planner, mission, observer);
}

std::size_t legs_of_kind(const MissionReport& report, const std::string& kind) {
  std::size_t count = 0;
  for (const MissionLegReport& leg : report.legs) count += leg.kind == kind ? 1U : 0U;
  return count;
}

TEST(MissionExecutive, ServesTwoTasksThenReturnsAndLands) {
  Flight flight;
  FixedRoutes planner({{"north", {Vec3(0.0, 1.0, 1.5), Vec3(0.0, 2.0, 1.8)}},
                       {"east", {Vec3(1.0, 1.0, 1.5), Vec3(1.0, -1.0, 1.5)}}});
  std::size_t ticks = 0;
  const MissionReport report =
      fly(flight.sim, planner, flight.config, {"north", "east"},
          [&](std::size_t, const Telemetry&, const FollowerStatus&) { ++ticks; });
  EXPECT_EQ(report.outcome, MissionOutcome::kCompleted) << report.reason;
  EXPECT_EQ(report.tasks_served, (std::vector<std::string>{"north", "east"}));
  EXPECT_TRUE(report.landed);
  EXPECT_EQ(flight.sim.state(), FlightState::kPerched);
  ASSERT_EQ(report.legs.size(), 3U);
  EXPECT_EQ(report.legs[2].kind, "return");
  // The second task is planned from where the first ended; the return ends at the hover point.
  ASSERT_EQ(planner.starts.size(), 2U);
  EXPECT_TRUE(planner.starts[0].isApprox(flight.config.hover_point));
  EXPECT_TRUE(planner.starts[1].isApprox(Vec3(0.0, 2.0, 1.8)));
  EXPECT_TRUE(report.legs[2].route.waypoints.back().position.isApprox(flight.config.hover_point));
  EXPECT_GT(ticks, 100U);
  for (const SimEvent& event : flight.sim.events()) {
    EXPECT_NE(event.kind, SimEvent::Kind::kCollision) << event.time;
  }
}

TEST(MissionExecutive, RelaxesContactsBeforeReplanningAndOnTheWayBack) {
  Flight flight;
  // Behind the column (seen from the reel) the tether wraps it; the next task starts from
  // the last contact-free point, so the planner always plans from a straight tether.
  FixedRoutes planner({{"behind", {Vec3(1.0, 0.3, 1.4), Vec3(2.6, 0.5, 1.4), Vec3(3.2, 2.0, 1.4)}},
                       {"near", {Vec3(0.5, -1.0, 1.4)}}});
  const MissionReport report = fly(flight.sim, planner, flight.config, {"behind", "near"});
  ASSERT_EQ(report.outcome, MissionOutcome::kCompleted) << report.reason;
  ASSERT_GE(report.legs.size(), 2U);
  EXPECT_GT(report.legs[0].route.waypoints.back().contact_count(), 0U);
  EXPECT_EQ(legs_of_kind(report, "retrace"), 1U);
  EXPECT_EQ(report.legs[1].kind, "retrace");
  EXPECT_EQ(report.legs[1].route.waypoints.back().contact_count(), 0U);
  ASSERT_EQ(planner.starts.size(), 2U);
  EXPECT_TRUE(planner.starts[1].isApprox(report.legs[1].route.waypoints.back().position));
  EXPECT_TRUE(report.landed);
  EXPECT_TRUE(flight.sim.tether_contacts().empty());
}

TEST(MissionExecutive, ATaskWithoutAPlanIsSkippedAndReported) {
  Flight flight;
  FixedRoutes planner({{"north", {Vec3(0.0, 1.5, 1.5)}}});
  const MissionReport report = fly(flight.sim, planner, flight.config, {"nowhere", "north"});
  EXPECT_EQ(report.outcome, MissionOutcome::kPartial);
  EXPECT_EQ(report.tasks_served, std::vector<std::string>{"north"});
  ASSERT_FALSE(report.legs.empty());
  EXPECT_FALSE(report.legs[0].planned);
  EXPECT_NE(report.legs[0].reason.find("no route to nowhere"), std::string::npos);
  EXPECT_TRUE(report.landed);
}

TEST(MissionExecutive, LostTelemetryMakesItHoldThenReturnAndLand) {
  Flight flight;
  // The link drops for 6 s during the transit; the executor holds, gives up after its 3 s.
  FaultInjectingVehicle vehicle(flight.sim, {{20.0, 6.0}});
  FixedRoutes planner({{"far", {Vec3(0.0, 1.0, 1.5), Vec3(0.0, 3.0, 1.5), Vec3(-2.0, 3.0, 1.5)}}});
  const MissionReport report = fly(vehicle, planner, flight.config, {"far"});
  EXPECT_EQ(report.outcome, MissionOutcome::kReturnedOnFault) << report.reason;
  EXPECT_NE(report.reason.find("inputs bad"), std::string::npos) << report.reason;
  EXPECT_TRUE(report.tasks_served.empty());
  EXPECT_EQ(legs_of_kind(report, "return"), 1U);
  EXPECT_TRUE(report.landed);
  EXPECT_GT(vehicle.samples_lost(), 0U);
}

TEST(MissionExecutive, TheTetherLimitIsAFault) {
  Flight flight(3.0);
  FixedRoutes planner({{"too-far", {Vec3(0.0, 1.5, 1.5), Vec3(0.0, 3.5, 1.5)}}});
  const MissionReport report = fly(flight.sim, planner, flight.config, {"too-far"});
  EXPECT_EQ(report.outcome, MissionOutcome::kReturnedOnFault) << report.reason;
  EXPECT_NE(report.reason.find("tether is at its limit"), std::string::npos) << report.reason;
  EXPECT_TRUE(report.landed);
}

TEST(MissionExecutive, CollisionRiskIsAFault) {
  Flight flight;
  // A clearance function that reports an obstacle beyond y = 1 m.
  flight.config.clearance_at = [](const Vec3& p) { return p.y() > 1.0 ? -0.5 : 1.0; };
  FixedRoutes planner({{"north", {Vec3(0.0, 2.0, 1.5)}}});
  const MissionReport report = fly(flight.sim, planner, flight.config, {"north"});
  EXPECT_EQ(report.outcome, MissionOutcome::kReturnedOnFault) << report.reason;
  EXPECT_NE(report.reason.find("collision risk"), std::string::npos) << report.reason;
  EXPECT_TRUE(report.landed);
}

TEST(MissionSafety, AnyCollisionOrForbiddenContactMakesTheMissionUnsafe) {
  MissionSafety safety;
  EXPECT_FALSE(safety.unsafe());
  EXPECT_EQ(safety.reason(), "");
  EXPECT_STREQ(reported_outcome(MissionOutcome::kCompleted, safety), "completed");
  EXPECT_STREQ(reported_outcome(MissionOutcome::kPartial, safety), "partial");

  safety.collisions = {"cabinet", "desk", "cabinet"};
  EXPECT_TRUE(safety.unsafe());
  EXPECT_EQ(safety.reason(), "3 collisions (cabinet, desk)");
  for (const MissionOutcome outcome :
       {MissionOutcome::kCompleted, MissionOutcome::kPartial, MissionOutcome::kReturnedOnFault,
        MissionOutcome::kLandedInPlace}) {
    EXPECT_STREQ(reported_outcome(outcome, safety), "unsafe") << to_string(outcome);
  }

  MissionSafety tether_only;
  tether_only.forbidden_contacts = {"ball"};
  EXPECT_TRUE(tether_only.unsafe());
  EXPECT_STREQ(reported_outcome(MissionOutcome::kCompleted, tether_only), "unsafe");
  EXPECT_EQ(tether_only.reason(), "1 tether contact on an object that forbids it (ball)");
  safety.forbidden_contacts = {"ball", "ball"};
  EXPECT_EQ(safety.reason(),
            "3 collisions (cabinet, desk), 2 tether contacts on objects that forbid them (ball)");
}

// Around the vehicle a mission flies: whether the last command it sent was zero rates.
class CommandRecorder final : public SteppedVehicle {
 public:
  explicit CommandRecorder(SteppedVehicle& inner) : inner_(inner) {}
  void advance() override { inner_.advance(); }
  double time() const override { return inner_.time(); }
  std::optional<Telemetry> latest_telemetry() const override { return inner_.latest_telemetry(); }
  void send(const VehicleCommand& command) override {
    still_ = holds_still(command);
    ++sent_;
    inner_.send(command);
  }
  void take_off() override { inner_.take_off(); }
  void land() override { inner_.land(); }
  void motor_stop() override { inner_.motor_stop(); }
  const RateLimits& limits() const override { return inner_.limits(); }
  double telemetry_period() const override { return inner_.telemetry_period(); }
  // Nothing sent yet, or zero rates last.
  bool still() const { return still_; }
  std::size_t sent() const { return sent_; }

 private:
  SteppedVehicle& inner_;
  bool still_ = true;
  std::size_t sent_ = 0;
};

// Around a planner: counts the plans asked for while the vehicle's last command was not zero
// (planning takes up to seconds, and a vehicle keeps flying on its last rates meanwhile).
class StillWhilePlanning final : public MissionPlanner {
 public:
  StillWhilePlanning(MissionPlanner& inner, const CommandRecorder& vehicle)
      : inner_(inner), vehicle_(vehicle) {}
  MissionRoute plan_to(const std::string& task, const Vec3& from,
                       const std::atomic<bool>& stop) override {
    ++plans;
    if (vehicle_.sent() > 0 && !vehicle_.still()) ++moving;
    return inner_.plan_to(task, from, stop);
  }
  int plans = 0;
  int moving = 0;

 private:
  MissionPlanner& inner_;
  const CommandRecorder& vehicle_;
};

// Every leg ends on zero rates: after a path flown to its end, after a task with no plan, and
// after a fault, the vehicle holds while the next leg is planned.
TEST(MissionExecutive, TheVehicleHoldsOnZeroRatesAcrossEveryLegBoundary) {
  {
    Flight flight;
    CommandRecorder vehicle(flight.sim);
    FixedRoutes routes({{"north", {Vec3(0.0, 1.0, 1.5), Vec3(0.0, 2.0, 1.8)}},
                        {"east", {Vec3(1.0, 1.0, 1.5), Vec3(1.0, -1.0, 1.5)}}});
    StillWhilePlanning planner(routes, vehicle);
    const MissionReport report = fly(vehicle, planner, flight.config, {"north", "nowhere", "east"});
    EXPECT_EQ(report.tasks_served, (std::vector<std::string>{"north", "east"})) << report.reason;
    EXPECT_EQ(planner.plans, 3);
    EXPECT_EQ(planner.moving, 0);
  }
  {
    Flight flight;
    FaultInjectingVehicle lossy(flight.sim, {{20.0, 6.0}});
    CommandRecorder vehicle(lossy);
    FixedRoutes routes({{"far", {Vec3(0.0, 1.0, 1.5), Vec3(0.0, 3.0, 1.5), Vec3(-2.0, 3.0, 1.5)}},
                        {"north", {Vec3(0.0, 1.0, 1.5)}}});
    StillWhilePlanning planner(routes, vehicle);
    const MissionReport report = fly(vehicle, planner, flight.config, {"far", "north"});
    EXPECT_EQ(report.outcome, MissionOutcome::kReturnedOnFault) << report.reason;
    EXPECT_EQ(planner.moving, 0);
    EXPECT_TRUE(vehicle.still());  // landed on zero rates too
  }
}

// One control tick of a live loop: the vehicle moves on, the mission steps, its answer is sent.
MissionTick tick(SteppedVehicle& vehicle, MissionExecutive& mission) {
  vehicle.advance();
  MissionTick out = mission.step(vehicle.time(), vehicle.latest_telemetry());
  apply(out.command, out.request, vehicle);
  return out;
}

// As on a live loop, the plan is answered ticks after it was asked for (a worker thread): the
// mission keeps stepping and the vehicle holds on zero rates until the answer comes.
TEST(MissionExecutive, TheVehicleHoldsOnZeroRatesWhileAPlanIsUnderWay) {
  Flight flight;
  FixedRoutes planner({{"north", {Vec3(0.0, 1.0, 1.5), Vec3(0.0, 2.0, 1.8)}}});
  MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                           {"north"});
  while (!mission.plan_request() && !mission.finished()) tick(flight.sim, mission);
  ASSERT_TRUE(mission.plan_request().has_value());
  const PlanRequest request = *mission.plan_request();
  EXPECT_EQ(request.task, "north");
  EXPECT_TRUE(request.from.isApprox(flight.config.hover_point));
  const Vec3 before = flight.sim.true_position();
  int ticks = 0;
  int held = 0;
  while (flight.sim.time() < request.requested_at + 2.0) {  // planning takes 2 s
    const MissionTick out = tick(flight.sim, mission);
    ++ticks;
    held += holds_still(out.command) && out.request == FlightRequest::kNone ? 1 : 0;
    EXPECT_EQ(out.leg, kNoLeg);
  }
  EXPECT_GE(ticks, 39);
  EXPECT_EQ(held, ticks);
  EXPECT_LT((flight.sim.true_position() - before).norm(), 0.3);  // the hover's wander only
  mission.plan_done(answer(planner, request));
  EXPECT_FALSE(mission.plan_request().has_value());
  while (!mission.finished()) tick(flight.sim, mission);
  const MissionReport& report = mission.report();
  EXPECT_EQ(report.outcome, MissionOutcome::kCompleted) << report.reason;
  EXPECT_EQ(report.tasks_served, std::vector<std::string>{"north"});
  EXPECT_GE(report.legs.at(0).execution.start_time, request.requested_at + 2.0);
}

// A plan not answered by its deadline is given up: the task is reported without a plan, the
// mission goes on, and the late answer changes nothing.
TEST(MissionExecutive, APlanPastItsDeadlineIsGivenUpAndItsLateAnswerIgnored) {
  Flight flight;
  flight.config.plan_deadline = 0.5;
  FixedRoutes planner({{"north", {Vec3(0.0, 1.0, 1.5)}}, {"east", {Vec3(1.0, -1.0, 1.5)}}});
  MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                           {"north", "east"});
  mission.plan_done(PlanAnswer{});  // nothing asked yet: ignored
  while (!mission.plan_request()) tick(flight.sim, mission);
  const PlanRequest late = *mission.plan_request();
  while (mission.plan_request() && mission.plan_request()->id == late.id) {
    EXPECT_TRUE(holds_still(tick(flight.sim, mission).command));
  }
  EXPECT_NEAR(flight.sim.time() - late.requested_at, 0.55, 0.051);
  ASSERT_TRUE(mission.plan_request().has_value());
  EXPECT_EQ(mission.plan_request()->task, "east");
  const PlanRequest next = *mission.plan_request();
  mission.plan_done(answer(planner, late));  // too late: ignored
  EXPECT_EQ(mission.plan_request()->id, next.id);
  mission.plan_done(answer(planner, next));
  while (!mission.finished()) tick(flight.sim, mission);
  const MissionReport& report = mission.report();
  EXPECT_EQ(report.outcome, MissionOutcome::kPartial) << report.reason;
  EXPECT_EQ(report.tasks_served, std::vector<std::string>{"east"});
  ASSERT_FALSE(report.legs.empty());
  EXPECT_FALSE(report.legs[0].planned);
  EXPECT_NE(report.legs[0].reason.find("no plan within the 0.5 s deadline"), std::string::npos)
      << report.legs[0].reason;
}

// In simulated time the clock waits for the planner: a seed flies the same mission again, to
// the tick.
TEST(MissionExecutive, ASeedFliesTheSameMissionTwice) {
  std::vector<MissionReport> reports;
  std::vector<Vec3> ends;
  for (int run = 0; run < 2; ++run) {
    Flight flight;
    FixedRoutes planner(
        {{"behind", {Vec3(1.0, 0.3, 1.4), Vec3(2.6, 0.5, 1.4), Vec3(3.2, 2.0, 1.4)}},
         {"near", {Vec3(0.5, -1.0, 1.4)}}});
    reports.push_back(fly(flight.sim, planner, flight.config, {"behind", "near"}));
    ends.push_back(flight.sim.true_position());
  }
  ASSERT_EQ(reports[0].log.size(), reports[1].log.size());
  for (std::size_t i = 0; i < reports[0].log.size(); ++i) {
    EXPECT_EQ(reports[0].log[i].time, reports[1].log[i].time) << reports[0].log[i].what;
    EXPECT_EQ(reports[0].log[i].what, reports[1].log[i].what);
  }
  EXPECT_EQ(ends[0], ends[1]);
}

// Steps `mission` on the flight's simulator, answering plans at once, until `until` holds after
// a tick (or the mission ends, or `timeout` simulated seconds pass); returns the last tick.
MissionTick fly_until(Flight& flight, MissionExecutive& mission, MissionPlanner& planner,
                      const std::function<bool(const MissionTick&)>& until,
                      double timeout = 300.0) {
  MissionTick last;
  const double end = flight.sim.time() + timeout;
  while (!mission.finished() && flight.sim.time() < end) {
    last = tick(flight.sim, mission);
    while (mission.plan_request()) mission.plan_done(answer(planner, *mission.plan_request()));
    if (until(last)) break;
  }
  return last;
}

// Well into the first transit leg.
const auto kInTransit = [](const MissionTick& tick) {
  return tick.leg == 0 && tick.status.waypoint >= 2;
};

MissionReport fly_to_the_end(Flight& flight, MissionExecutive& mission, MissionPlanner& planner) {
  fly_until(flight, mission, planner, [](const MissionTick&) { return false; });
  return mission.report();
}

// A mission to "north" flown until it is well into its transit, for the commands to act on.
struct NorthInTransit {
  Flight flight;
  FixedRoutes planner{
      {{"north", {Vec3(0.0, 1.0, 1.5), Vec3(0.0, 2.0, 1.8), Vec3(-1.0, 2.5, 1.8)}}}};
  MissionExecutive mission{
      flight.sim.limits(), flight.sim.telemetry_period(), flight.config, {"north"}};
  NorthInTransit() { fly_until(flight, mission, planner, kInTransit); }
  CommandAnswer command(OperatorCommandKind kind, bool confirmed = false) {
    return mission.command({kind, confirmed}, flight.sim.time());
  }
  MissionTick tick() { return tava::tick(flight.sim, mission); }
  MissionReport to_the_end() { return fly_to_the_end(flight, mission, planner); }
};

TEST(OperatorCommands, HoldStopsTheLegOnZeroRatesAndGoFinishesIt) {
  NorthInTransit run;
  ASSERT_FALSE(run.mission.finished());
  const CommandAnswer held = run.command(OperatorCommandKind::kHold);
  EXPECT_TRUE(held.accepted) << held.reason;
  const Vec3 there = run.flight.sim.true_position();
  const double until = run.flight.sim.time() + 3.0;
  while (run.flight.sim.time() < until) {
    const MissionTick out = run.tick();
    EXPECT_TRUE(holds_still(out.command));
    EXPECT_EQ(out.leg, kNoLeg);
  }
  EXPECT_LT((run.flight.sim.true_position() - there).norm(), 0.3);  // the lag and wander only
  EXPECT_TRUE(run.command(OperatorCommandKind::kHold).accepted);    // holding already
  EXPECT_TRUE(run.command(OperatorCommandKind::kGo).accepted);
  const MissionReport report = run.to_the_end();
  EXPECT_EQ(report.outcome, MissionOutcome::kCompleted) << report.reason;
  EXPECT_EQ(report.tasks_served, std::vector<std::string>{"north"});
  ASSERT_EQ(report.legs.size(), 3U);
  EXPECT_EQ(report.legs[0].execution.outcome, ExecutionOutcome::kInterrupted);
  EXPECT_EQ(report.legs[1].kind, "transit");
  EXPECT_EQ(report.legs[1].execution.outcome, ExecutionOutcome::kCompleted);
  EXPECT_EQ(report.legs[2].kind, "return");
  EXPECT_TRUE(report.landed);
}

TEST(OperatorCommands, ReturnGivesTheTasksUpAndComesBack) {
  Flight flight;
  FixedRoutes planner({{"north", {Vec3(0.0, 1.0, 1.5), Vec3(0.0, 2.0, 1.8), Vec3(-1.0, 2.5, 1.8)}},
                       {"east", {Vec3(1.0, -1.0, 1.5)}}});
  MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                           {"north", "east"});
  fly_until(flight, mission, planner, kInTransit);
  const CommandAnswer called = mission.command({OperatorCommandKind::kReturn}, flight.sim.time());
  EXPECT_TRUE(called.accepted) << called.reason;
  const MissionReport report = fly_to_the_end(flight, mission, planner);
  EXPECT_EQ(report.outcome, MissionOutcome::kReturnedOnCommand) << report.reason;
  EXPECT_TRUE(report.tasks_served.empty());
  EXPECT_TRUE(report.landed);
  EXPECT_EQ(flight.sim.state(), FlightState::kPerched);
  EXPECT_EQ(planner.starts.size(), 1U);  // east was never planned
  EXPECT_EQ(report.legs.back().kind, "return");
}

TEST(OperatorCommands, CommandsItCannotTakeAreRefusedAndChangeNothing) {
  Flight flight;
  FixedRoutes planner({{"north", {Vec3(0.0, 1.0, 1.5), Vec3(0.0, 2.0, 1.8)}}});
  MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                           {"north"});
  for (const OperatorCommandKind kind :
       {OperatorCommandKind::kHold, OperatorCommandKind::kGo, OperatorCommandKind::kReturn,
        OperatorCommandKind::kLand, OperatorCommandKind::kEmergencyStop,
        OperatorCommandKind::kClearEmergencyStop, OperatorCommandKind::kMotorStop}) {
    const CommandAnswer answer = mission.command({kind}, flight.sim.time());
    EXPECT_FALSE(answer.accepted) << to_string(kind);
    EXPECT_FALSE(answer.reason.empty()) << to_string(kind);
  }
  tick(flight.sim, mission);  // taking off now
  EXPECT_NE(
      mission.command({OperatorCommandKind::kHold}, flight.sim.time()).reason.find("taking off"),
      std::string::npos);
  fly_until(flight, mission, planner, kInTransit);
  EXPECT_FALSE(
      mission.command({OperatorCommandKind::kGo}, flight.sim.time()).accepted);  // not holding
  EXPECT_FALSE(
      mission.command({OperatorCommandKind::kClearEmergencyStop}, flight.sim.time()).accepted);
  const CommandAnswer unconfirmed =
      mission.command({OperatorCommandKind::kMotorStop, false}, flight.sim.time());
  EXPECT_FALSE(unconfirmed.accepted);
  EXPECT_NE(unconfirmed.reason.find("confirmation"), std::string::npos);
  const MissionReport report = fly_to_the_end(flight, mission, planner);
  EXPECT_EQ(report.outcome, MissionOutcome::kCompleted) << report.reason;
  EXPECT_EQ(report.legs.size(), 2U);  // the transit flown in one, and the return
  const MissionReport& ended = mission.report();
  EXPECT_FALSE(
      mission.command({OperatorCommandKind::kHold}, flight.sim.time()).accepted);  // it has ended
  EXPECT_EQ(ended.outcome, MissionOutcome::kCompleted);
}

TEST(OperatorCommands, AnEmergencyStopIsLatchedUntilCleared) {
  NorthInTransit run;
  EXPECT_TRUE(run.command(OperatorCommandKind::kEmergencyStop).accepted);
  for (const OperatorCommandKind kind :
       {OperatorCommandKind::kGo, OperatorCommandKind::kHold, OperatorCommandKind::kReturn,
        OperatorCommandKind::kLand}) {
    const CommandAnswer answer = run.command(kind);
    EXPECT_FALSE(answer.accepted) << to_string(kind);
    EXPECT_NE(answer.reason.find("clear it first"), std::string::npos) << answer.reason;
  }
  const double until = run.flight.sim.time() + 2.0;
  while (run.flight.sim.time() < until) EXPECT_TRUE(holds_still(run.tick().command));
  EXPECT_TRUE(run.command(OperatorCommandKind::kClearEmergencyStop).accepted);
  EXPECT_TRUE(holds_still(run.tick().command));  // still holding
  EXPECT_TRUE(run.command(OperatorCommandKind::kGo).accepted);
  const MissionReport report = run.to_the_end();
  EXPECT_EQ(report.outcome, MissionOutcome::kCompleted) << report.reason;
  EXPECT_EQ(report.tasks_served, std::vector<std::string>{"north"});
}

TEST(OperatorCommands, LandingIsRefusedWhileTheTetherWrapsAContact) {
  Flight flight;
  FixedRoutes planner(
      {{"behind", {Vec3(1.0, 0.3, 1.4), Vec3(2.6, 0.5, 1.4), Vec3(3.2, 2.0, 1.4)}}});
  MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                           {"behind"});
  const MissionTick wrapped = fly_until(flight, mission, planner, [](const MissionTick& out) {
    return out.leg == 0 && out.status.contact_count > 0;
  });
  ASSERT_GT(wrapped.status.contact_count, 0U);
  const CommandAnswer land = mission.command({OperatorCommandKind::kLand}, flight.sim.time());
  EXPECT_FALSE(land.accepted);
  EXPECT_NE(land.reason.find("return first"), std::string::npos) << land.reason;
  EXPECT_TRUE(mission.command({OperatorCommandKind::kReturn}, flight.sim.time()).accepted);
  const MissionReport report = fly_to_the_end(flight, mission, planner);
  EXPECT_EQ(report.outcome, MissionOutcome::kReturnedOnCommand) << report.reason;
  EXPECT_TRUE(report.landed);
  EXPECT_TRUE(flight.sim.tether_contacts().empty());
}

TEST(OperatorCommands, LandFromWhereItIsWithAStraightTether) {
  NorthInTransit run;
  EXPECT_TRUE(run.command(OperatorCommandKind::kLand).accepted);
  const MissionReport report = run.to_the_end();
  EXPECT_EQ(report.outcome, MissionOutcome::kLandedInPlace) << report.reason;
  EXPECT_NE(report.reason.find("operator"), std::string::npos);
  EXPECT_TRUE(report.landed);
  EXPECT_TRUE(report.tasks_served.empty());
}

TEST(OperatorCommands, AConfirmedMotorStopStopsTheMotorsAtTheNextTick) {
  NorthInTransit run;
  EXPECT_TRUE(run.command(OperatorCommandKind::kMotorStop, true).accepted);
  EXPECT_FALSE(run.mission.finished());  // until the request has gone out
  const MissionTick out = run.tick();
  EXPECT_TRUE(run.mission.finished());
  EXPECT_EQ(out.request, FlightRequest::kMotorStop);
  EXPECT_TRUE(holds_still(out.command));
  run.flight.sim.advance();
  EXPECT_EQ(run.flight.sim.state(), FlightState::kMotorsStopped);
  EXPECT_EQ(run.mission.report().outcome, MissionOutcome::kMotorsStopped);
}

// A vehicle that never leaves the platform.
class GroundedVehicle final : public SteppedVehicle {
 public:
  void advance() override { time_ += 0.05; }
  double time() const override { return time_; }
  std::optional<Telemetry> latest_telemetry() const override {
    Telemetry telemetry;
    telemetry.time = time_;
    return telemetry;
  }
  void send(const VehicleCommand&) override {}
  void take_off() override {}
  void land() override {}
  void motor_stop() override {}
  const RateLimits& limits() const override { return limits_; }
  double telemetry_period() const override { return 0.05; }

 private:
  RateLimits limits_;
  double time_ = 0.0;
};

TEST(MissionExecutive, AFailedTakeOffEndsTheMission) {
  GroundedVehicle vehicle;
  FixedRoutes planner({{"north", {Vec3(0.0, 1.5, 1.5)}}});
  MissionConfig config;
  config.executor.take_off_timeout = 2.0;
  const MissionReport report = fly(vehicle, planner, config, {"north"});
  EXPECT_EQ(report.outcome, MissionOutcome::kNotFlying);
  EXPECT_TRUE(planner.starts.empty());
  EXPECT_NE(report.reason.find("take-off"), std::string::npos);
}

// Routes through fixed points, and to a chosen viewpoint: a runner-up k is the best route's
// end moved k metres along -x; a manual viewpoint is flown to straight from where the plan
// starts, unless it is `unsafe` (then no safe route).
class ChoosingRoutes final : public MissionPlanner {
 public:
  explicit ChoosingRoutes(std::map<std::string, std::vector<Vec3>> routes)
      : best_(std::move(routes)) {}
  MissionRoute plan_to(const std::string& task, const Vec3& from,
                       const std::atomic<bool>& stop) override {
    return best_.plan_to(task, from, stop);
  }
  MissionRoute plan_view(const std::string& task, const ViewChoice& choice, const Vec3& from,
                         const std::atomic<bool>& stop) override {
    MissionRoute route = best_.plan_to(task, from, stop);
    if (choice.kind == ViewChoice::Kind::kBest) return route;
    Vec3 target = choice.viewpoint;
    if (choice.kind == ViewChoice::Kind::kRunnerUp) {
      target = route.viewpoint - static_cast<double>(choice.runner_up) * Vec3::UnitX();
    }
    if (choice.kind == ViewChoice::Kind::kManual && (target - unsafe).norm() < 1e-9) {
      throw InfeasibleError("no safe route to it");
    }
    route.waypoints.resize(1);
    PlannedWaypoint end = route.waypoints.front();
    end.position = target;
    route.waypoints.push_back(end);
    route.viewpoint = target;
    return route;
  }
  Vec3 unsafe = Vec3::Constant(1e9);

 private:
  FixedRoutes best_;
};

const std::map<std::string, std::vector<Vec3>> kTwoTasks = {
    {"north", {Vec3(0.0, 1.0, 1.5), Vec3(0.0, 2.0, 1.8), Vec3(-1.0, 2.5, 1.8)}},
    {"east", {Vec3(1.0, 1.0, 1.5), Vec3(1.5, -1.0, 1.5)}}};

bool logged(const MissionReport& report, const std::string& part) {
  for (const MissionLogEntry& entry : report.log) {
    if (entry.what.find(part) != std::string::npos) return true;
  }
  return false;
}

// `assist` in transit: the task under way is given up, the new one served, then the rest.
TEST(OperatorCommands, AssistServesTheNewTaskNowThenTheRest) {
  Flight flight;
  ChoosingRoutes planner(kTwoTasks);
  MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                           {"north"});
  fly_until(flight, mission, planner, kInTransit);
  OperatorCommand assist(OperatorCommandKind::kAssist);
  assist.task = "east";
  const CommandAnswer answered = mission.command(assist, flight.sim.time());
  EXPECT_TRUE(answered.accepted) << answered.reason;
  const MissionReport report = fly_to_the_end(flight, mission, planner);
  EXPECT_EQ(report.tasks_served, std::vector<std::string>{"east"});
  // North was given up on the operator's word: not a task the mission failed.
  EXPECT_EQ(report.outcome, MissionOutcome::kCompleted) << report.reason;
  EXPECT_TRUE(logged(report, "north: given up for east"));
  EXPECT_TRUE(report.landed);
}

// Refused commands change nothing: the mission flies exactly as without them.
TEST(OperatorCommands, RefusedChoicesChangeNothing) {
  const auto fly = [](bool with_refusals) {
    Flight flight;
    flight.config.task_problem = [](const std::string& task) {
      return task == "north" || task == "east" ? "" : "no task '" + task + "'";
    };
    flight.config.viewpoint_problem = [](const Vec3& point) {
      return point.z() < 0.0 ? std::string("lies outside the map") : std::string();
    };
    ChoosingRoutes planner(kTwoTasks);
    MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                             {"north"});
    if (with_refusals) {
      OperatorCommand early(OperatorCommandKind::kAssist);
      early.task = "east";
      EXPECT_NE(mission.command(early, 0.0).reason.find("not flying yet"), std::string::npos);
    }
    fly_until(flight, mission, planner, kInTransit);
    if (with_refusals) {
      OperatorCommand unknown(OperatorCommandKind::kAssist);
      unknown.task = "west";
      EXPECT_EQ(mission.command(unknown, flight.sim.time()).reason, "no task 'west'");
      OperatorCommand below(OperatorCommandKind::kChooseViewpoint);
      below.view.kind = ViewChoice::Kind::kManual;
      below.view.viewpoint = Vec3(0.0, 1.0, -1.0);
      EXPECT_EQ(mission.command(below, flight.sim.time()).reason,
                "the viewpoint (0.00, 1.00, -1.00) lies outside the map");
      OperatorCommand ranked(OperatorCommandKind::kChooseViewpoint);
      ranked.view.kind = ViewChoice::Kind::kRunnerUp;
      for (const std::size_t k : {std::size_t{0}, std::size_t{5}}) {
        ranked.view.runner_up = k;
        EXPECT_FALSE(mission.command(ranked, flight.sim.time()).accepted) << k;
      }
      OperatorCommand best(OperatorCommandKind::kChooseViewpoint);
      EXPECT_FALSE(mission.command(best, flight.sim.time()).accepted);
    }
    const MissionReport report = fly_to_the_end(flight, mission, planner);
    return std::make_pair(report, flight.sim.true_position());
  };
  const auto [plain, plain_end] = fly(false);
  const auto [refused, refused_end] = fly(true);
  EXPECT_EQ(refused.outcome, plain.outcome);
  EXPECT_EQ(refused.legs.size(), plain.legs.size());
  EXPECT_EQ(refused_end, plain_end);  // the same flight to the last sample
}

// A runner-up or a manual viewpoint re-plans the task under way to it.
TEST(OperatorCommands, ChooseViewpointReplansTheTaskUnderWay) {
  for (const ViewChoice::Kind kind : {ViewChoice::Kind::kRunnerUp, ViewChoice::Kind::kManual}) {
    Flight flight;
    ChoosingRoutes planner(kTwoTasks);
    MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                             {"north"});
    fly_until(flight, mission, planner, kInTransit);
    OperatorCommand choose(OperatorCommandKind::kChooseViewpoint);
    choose.view.kind = kind;
    choose.view.runner_up = 1;
    choose.view.viewpoint = Vec3(0.5, 2.0, 1.6);
    const CommandAnswer answered = mission.command(choose, flight.sim.time());
    EXPECT_TRUE(answered.accepted) << answered.reason;
    const MissionReport report = fly_to_the_end(flight, mission, planner);
    EXPECT_EQ(report.outcome, MissionOutcome::kCompleted) << report.reason;
    ASSERT_GE(report.legs.size(), 3U);
    EXPECT_EQ(report.legs[0].execution.outcome, ExecutionOutcome::kInterrupted);
    const Vec3 expected =
        kind == ViewChoice::Kind::kManual ? choose.view.viewpoint : Vec3(-2.0, 2.5, 1.8);
    EXPECT_EQ(report.legs[1].route.viewpoint, expected);
    EXPECT_EQ(report.legs[1].execution.outcome, ExecutionOutcome::kCompleted);
  }
}

// A chosen viewpoint with no safe route: the task's best one is planned instead.
TEST(OperatorCommands, AChosenViewpointWithoutASafeRouteFallsBackToTheBest) {
  Flight flight;
  ChoosingRoutes planner(kTwoTasks);
  planner.unsafe = Vec3(0.5, 2.0, 1.6);
  MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                           {"north"});
  fly_until(flight, mission, planner, kInTransit);
  OperatorCommand choose(OperatorCommandKind::kChooseViewpoint);
  choose.view.kind = ViewChoice::Kind::kManual;
  choose.view.viewpoint = planner.unsafe;
  EXPECT_TRUE(mission.command(choose, flight.sim.time()).accepted);
  const MissionReport report = fly_to_the_end(flight, mission, planner);
  EXPECT_TRUE(logged(report, "no safe plan to the chosen viewpoint: no safe route to it"));
  EXPECT_EQ(report.tasks_served, std::vector<std::string>{"north"});
  EXPECT_EQ(report.legs[1].route.viewpoint, Vec3(-1.0, 2.5, 1.8));
}

}  // namespace
}  // namespace tava
