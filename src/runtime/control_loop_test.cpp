#include "tava/runtime/control_loop.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "assist/mission_test_support.hpp"
#include "runtime/runtime_test_support.hpp"
#include "tava/assist/stepped_flight.hpp"

namespace tava {
namespace {

using test_support::FixedRoutes;
using test_support::Flight;

const std::map<std::string, std::vector<Vec3>> kRoutes = {
    {"north", {Vec3(0.0, 1.0, 1.5), Vec3(0.0, 2.0, 1.8)}},
    {"east", {Vec3(1.0, 1.0, 1.5), Vec3(1.0, -1.0, 1.5)}}};

// Routes through fixed points, each after `seconds` of wall time, or when stopped.
class SlowRoutes final : public MissionPlanner {
 public:
  explicit SlowRoutes(double seconds) : routes_(kRoutes), seconds_(seconds) {}
  MissionRoute plan_to(const std::string& task, const Vec3& from,
                       const std::atomic<bool>& stop) override {
    if (test_support::wait_unless_stopped(seconds_, stop)) {
      ++stopped;
      throw InfeasibleError("stopped");
    }
    return routes_.plan_to(task, from, stop);
  }
  std::atomic<int> stopped{0};

 private:
  FixedRoutes routes_;
  double seconds_;
};

// In simulated time the loop waits for the worker: it flies the mission of fly_mission, tick
// for tick, although the plans are made on another thread.
TEST(ControlLoop, InSimulatedTimeItFliesTheSameMissionAsTheBatchLoop) {
  Flight batch;
  FixedRoutes batch_routes(kRoutes);
  MissionExecutive batch_mission(batch.sim.limits(), batch.sim.telemetry_period(), batch.config,
                                 {"north", "east"});
  const MissionReport expected = fly_mission(batch.sim, batch_routes, batch_mission);

  Flight live;
  FixedRoutes live_routes(kRoutes);
  MissionExecutive mission(live.sim.limits(), live.sim.telemetry_period(), live.config,
                           {"north", "east"});
  SimulatedClock clock;
  PlanningWorker worker(live_routes);
  LiveBus bus;
  const auto ticks = bus.ticks.subscribe(100000);
  const auto log = bus.log.subscribe(1000);
  ControlLoop loop(clock, live.sim, worker, ControlLoopConfig{}, &bus);
  const LoopReport timing = loop.run(mission, test_support::stepping(live.sim));
  const MissionReport& report = mission.report();
  EXPECT_EQ(report.outcome, MissionOutcome::kCompleted) << report.reason;
  ASSERT_EQ(report.log.size(), expected.log.size());
  for (std::size_t i = 0; i < report.log.size(); ++i) {
    EXPECT_EQ(report.log[i].time, expected.log[i].time);
    EXPECT_EQ(report.log[i].what, expected.log[i].what);
  }
  EXPECT_EQ(live.sim.true_position(), batch.sim.true_position());
  EXPECT_EQ(timing.plans, 2U);
  EXPECT_EQ(timing.lateness_max, 0.0);
  EXPECT_EQ(ticks->drain().size(), timing.ticks);
  EXPECT_EQ(log->drain().size(), report.log.size());
}

// On the wall clock the ticks go on while the worker plans; the vehicle holds on zero rates.
TEST(ControlLoop, OnTheWallClockTicksGoOnWhilePlanning) {
  Flight flight;
  SlowRoutes planner(0.2);  // 0.2 s of wall time: 4 s of the clock at speed 20
  MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                           {"north"});
  WallClock clock(20.0);
  PlanningWorker worker(planner);
  LiveBus bus;
  const auto ticks = bus.ticks.subscribe(100000);
  ControlLoop loop(clock, flight.sim, worker, ControlLoopConfig{}, &bus);
  const LoopReport timing = loop.run(mission, test_support::stepping(flight.sim));
  EXPECT_EQ(mission.report().outcome, MissionOutcome::kCompleted) << mission.report().reason;
  // Between take-off and the transit: 4 s of ticks at 20 Hz, every one on zero rates.
  const double hovering = mission.report().log.at(1).time;
  const double transit = mission.report().legs.at(0).execution.start_time;
  EXPECT_GT(transit - hovering, 2.0);
  std::size_t held = 0;
  for (const ControlTick& tick : ticks->drain()) {
    if (tick.time > hovering && tick.time < transit) {
      EXPECT_TRUE(holds_still(tick.command)) << tick.time;
      ++held;
    }
  }
  EXPECT_GT(held, 40U);
  EXPECT_EQ(timing.plans, 1U);
}

// A plan past the mission's deadline is given up and its search stopped; the mission goes on.
TEST(ControlLoop, APlanPastItsDeadlineIsStopped) {
  Flight flight;
  flight.config.plan_deadline = 1.0;
  SlowRoutes planner(30.0);
  MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                           {"north"});
  WallClock clock(10.0);
  PlanningWorker worker(planner);
  ControlLoop loop(clock, flight.sim, worker, ControlLoopConfig{});
  const auto start = std::chrono::steady_clock::now();
  const LoopReport timing = loop.run(mission, test_support::stepping(flight.sim));
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  EXPECT_LT(wall.count(), 10.0);  // it did not wait the 30 s out
  EXPECT_EQ(timing.plans_cancelled, 1U);
  worker.wait();
  EXPECT_EQ(planner.stopped, 1);
  EXPECT_EQ(mission.report().outcome, MissionOutcome::kPartial);
  EXPECT_TRUE(mission.report().landed);
}

TEST(ControlLoop, StopsOnZeroRatesAtItsDuration) {
  Flight flight;
  FixedRoutes planner(kRoutes);
  MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                           {"north"});
  SimulatedClock clock;
  PlanningWorker worker(planner);
  ControlLoopConfig config;
  config.max_duration = 8.0;
  ControlLoop loop(clock, flight.sim, worker, config);
  const LoopReport timing = loop.run(mission, test_support::stepping(flight.sim));
  EXPECT_TRUE(timing.stopped_at_duration);
  EXPECT_FALSE(mission.finished());
  EXPECT_EQ(timing.ticks, 160U);
  EXPECT_NEAR(flight.sim.time(), 8.0, 1e-9);
}

// The script's commands reach the mission at their times, posted ones before the next tick; each
// answer is kept and published.
TEST(ControlLoop, ScriptedAndPostedCommandsReachTheMission) {
  Flight flight;
  FixedRoutes planner(kRoutes);
  MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                           {"north", "east"});
  SimulatedClock clock;
  PlanningWorker worker(planner);
  LiveBus bus;
  const auto answers = bus.answers.subscribe(10);
  ControlLoopConfig config;
  config.commands = {{6.0, {OperatorCommandKind::kHold}}, {9.0, {OperatorCommandKind::kGo}}};
  ControlLoop loop(clock, flight.sim, worker, config, &bus);
  bool posted = false;
  const LoopReport report =
      loop.run(mission, test_support::stepping(flight.sim),
               [&](std::size_t, const Telemetry& telemetry, const FollowerStatus&) {
                 if (!posted && telemetry.time >= 15.0) {
                   loop.post({OperatorCommandKind::kReturn});
                   posted = true;
                 }
               });
  ASSERT_EQ(report.commands.size(), 3U);
  EXPECT_NEAR(report.commands[0].time, 6.0, 1e-9);
  EXPECT_NEAR(report.commands[1].time, 9.0, 1e-9);
  EXPECT_NEAR(report.commands[2].time, 15.05, 1e-9);  // the tick after it was posted
  for (const AnsweredCommand& given : report.commands) {
    EXPECT_TRUE(given.answer.accepted)
        << to_string(given.command.kind) << ": " << given.answer.reason;
  }
  EXPECT_EQ(answers->drain().size(), 3U);
  EXPECT_EQ(mission.report().outcome, MissionOutcome::kReturnedOnCommand)
      << mission.report().reason;
  EXPECT_TRUE(mission.report().landed);
}

}  // namespace
}  // namespace tava
