// The live loop: a fixed-rate control tick on a Clock that steps the mission, sends what it
// answers to the vehicle, publishes each tick on the bus, and hands plan requests to a
// PlanningWorker, so that planning never delays a tick (in simulated time the clock waits for
// the worker instead, and a seed gives the same flight).
#pragma once

#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "tava/assist/mission.hpp"
#include "tava/runtime/bus.hpp"
#include "tava/runtime/clock.hpp"
#include "tava/runtime/planning_worker.hpp"
#include "tava/vehicle/tethered_vehicle.hpp"

namespace tava {

struct ControlLoopConfig {
  double period = 0.05;       // seconds between ticks: 20 Hz, the follower's rate
  double max_duration = 0.0;  // stop (zero rates sent) after this many seconds; 0: no limit
  // Operator commands at times of the clock (a script, in time order), each given to the
  // mission at the first tick at or after its time.
  std::vector<TimedCommand> commands;
  // SCHED_FIFO priority of the loop's thread while it runs, where the system allows it
  // (CAP_SYS_NICE): other work on a busy machine then cannot delay a tick. 0: leave it.
  int realtime_priority = 20;
};

// An operator command and the mission's answer, with when it was given.
struct AnsweredCommand {
  double time = 0.0;  // the mission's clock at the tick it was given at
  OperatorCommand command;
  CommandAnswer answer;
};

// One control tick, as published.
struct ControlTick {
  double time = 0.0;                   // the mission's clock
  std::optional<Telemetry> telemetry;  // the newest sample it saw
  VehicleCommand command;              // what was sent
  FlightRequest request = FlightRequest::kNone;
  std::size_t leg = kNoLeg;
  FollowerStatus status;
  double lateness = 0.0;  // seconds the tick started after its due time
};

// A line of the mission's log, as published.
struct MissionLogLine {
  double time = 0.0;
  std::string what;
};

// The simulator's ground truth at a tick, published by whoever steps the simulator (there is
// none on hardware).
struct UavTruth {
  double time = 0.0;
  Vec3 position = Vec3::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  std::vector<Vec3> tether;  // the reel, the contacts, the UAV
};

// A plan the mission took, as published.
struct PlannedRoute {
  double time = 0.0;  // the mission's clock when it took it
  std::string task;
  MissionRoute route;
};

// What the live system publishes: the loop its ticks, log lines, answers and plans taken; the
// simulator's stepper its truth.
struct LiveBus {
  Topic<ControlTick> ticks;
  Topic<MissionLogLine> log;
  Topic<AnsweredCommand> answers;
  Topic<UavTruth> truth;
  Topic<PlannedRoute> plans;
};

// How a run went: how late ticks started (seconds), plans, commands.
struct LoopReport {
  std::size_t ticks = 0;
  double lateness_p50 = 0.0;
  double lateness_p99 = 0.0;
  double lateness_max = 0.0;
  std::size_t plans = 0;                  // plan requests handed to the worker
  std::size_t plans_cancelled = 0;        // given up by the mission (past its deadline)
  bool stopped_at_duration = false;       // max_duration ended it, not the mission
  bool realtime = false;                  // the loop ran at realtime_priority
  std::vector<AnsweredCommand> commands;  // every operator command, in the order given
};

class ControlLoop {
 public:
  // Each must outlive the loop.
  ControlLoop(Clock& clock, TetheredVehicle& vehicle, PlanningWorker& worker,
              const ControlLoopConfig& config, LiveBus* bus = nullptr);

  // Runs `mission` until it ends or max_duration passes. `step_world` is called first in each
  // tick and returns the world's time, which the mission then runs on (the simulator steps one
  // telemetry period); empty (hardware): the clock's time. `observer` sees every tick.
  LoopReport run(MissionExecutive& mission, const std::function<double()>& step_world = {},
                 const MissionObserver& observer = {});

  // An operator command from any thread (the server's); the loop gives it to the mission before
  // its next tick and publishes the answer.
  void post(const OperatorCommand& command);

 private:
  // Gives the mission the commands due by `now`: the script's, then those posted.
  void give_commands(MissionExecutive& mission, double now, LoopReport& report);

  // Hands the mission's request to the worker, takes its answer (published at `now` when the
  // mission takes it), cancels a plan given up.
  void exchange_plans(MissionExecutive& mission, double now, LoopReport& timing);

  Clock& clock_;
  TetheredVehicle& vehicle_;
  PlanningWorker& worker_;
  ControlLoopConfig config_;
  LiveBus* bus_;
  std::optional<std::uint64_t> submitted_;  // the request the worker has
  std::size_t next_scripted_ = 0;           // in config_.commands
  std::mutex posted_mutex_;
  std::vector<OperatorCommand> posted_;
};

}  // namespace tava
