#include "tava/runtime/control_loop.hpp"

#include <pthread.h>
#include <sched.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace tava {

namespace {

// Runs the calling thread at SCHED_FIFO `priority` until destroyed, where the system allows it.
class RealtimePriority {
 public:
  explicit RealtimePriority(int priority) {
    if (priority <= 0 || pthread_getschedparam(pthread_self(), &policy_, &param_) != 0) return;
    sched_param wanted{};
    wanted.sched_priority = priority;
    active_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &wanted) == 0;
    if (!active_) {
      spdlog::info("the control loop runs at normal priority (SCHED_FIFO {} not allowed here)",
                   priority);
    }
  }
  ~RealtimePriority() {
    if (active_) pthread_setschedparam(pthread_self(), policy_, &param_);
  }
  RealtimePriority(const RealtimePriority&) = delete;
  RealtimePriority& operator=(const RealtimePriority&) = delete;
  bool active() const { return active_; }

 private:
  int policy_ = SCHED_OTHER;
  sched_param param_{};
  bool active_ = false;
};

// The value below which `fraction` of `sorted` lies (nearest rank).
double quantile(const std::vector<double>& sorted, double fraction) {
  if (sorted.empty()) return 0.0;
  const auto rank = static_cast<std::size_t>(fraction * static_cast<double>(sorted.size() - 1));
  return sorted[rank];
}

}  // namespace

ControlLoop::ControlLoop(Clock& clock, TetheredVehicle& vehicle, PlanningWorker& worker,
                         const ControlLoopConfig& config, LiveBus* bus)
    : clock_(clock), vehicle_(vehicle), worker_(worker), config_(config), bus_(bus) {}

void ControlLoop::exchange_plans(MissionExecutive& mission, double now, LoopReport& report) {
  while (true) {
    if (std::optional<PlanAnswer> answer = worker_.take_answer()) {
      submitted_.reset();
      const std::optional<PlanRequest>& asked = mission.plan_request();
      if (bus_ != nullptr && answer->route && asked && asked->id == answer->id) {
        bus_->plans.publish(PlannedRoute{now, asked->task, *answer->route});
      }
      mission.plan_done(std::move(*answer));  // one the mission gave up is ignored there
    }
    const std::optional<PlanRequest>& request = mission.plan_request();
    if (submitted_ && (!request || request->id != *submitted_)) {
      // The mission gave this plan up (its deadline passed): stop the search.
      worker_.cancel();
      submitted_.reset();
      ++report.plans_cancelled;
    }
    if (request && !submitted_ && worker_.submit(*request)) {
      submitted_ = request->id;
      ++report.plans;
    }
    if (!clock_.simulated() || !submitted_) return;
    worker_.wait();  // simulated time stands still while the worker plans
  }
}

void ControlLoop::post(const OperatorCommand& command) {
  const std::lock_guard<std::mutex> lock(posted_mutex_);
  posted_.push_back(command);
}

void ControlLoop::give_commands(MissionExecutive& mission, double now, LoopReport& report) {
  std::vector<OperatorCommand> due;
  for (; next_scripted_ < config_.commands.size() && config_.commands[next_scripted_].at <= now;
       ++next_scripted_) {
    due.push_back(config_.commands[next_scripted_].command);
  }
  {
    const std::lock_guard<std::mutex> lock(posted_mutex_);
    due.insert(due.end(), posted_.begin(), posted_.end());
    posted_.clear();
  }
  for (const OperatorCommand& command : due) {
    const AnsweredCommand answered{now, command, mission.command(command, now)};
    if (bus_ != nullptr) bus_->answers.publish(answered);
    report.commands.push_back(answered);
  }
}

LoopReport ControlLoop::run(MissionExecutive& mission, const std::function<double()>& step_world,
                            const MissionObserver& observer) {
  LoopReport report;
  // Only on the wall clock does a tick's start matter; simulated time waits for it anyway.
  const RealtimePriority priority(clock_.simulated() ? 0 : config_.realtime_priority);
  report.realtime = priority.active();
  std::vector<double> lateness;
  std::size_t logged = 0;
  const double start = clock_.now();
  for (std::size_t k = 1; !mission.finished(); ++k) {
    const double due = start + static_cast<double>(k) * config_.period;
    if (config_.max_duration > 0.0 && due - start > config_.max_duration) {
      vehicle_.send(VehicleCommand{});  // the run ends; the vehicle holds
      report.stopped_at_duration = true;
      break;
    }
    clock_.sleep_until(due);
    ControlTick published;
    published.lateness = std::max(0.0, clock_.now() - due);
    lateness.push_back(published.lateness);
    published.time = step_world ? step_world() : clock_.now();
    give_commands(mission, published.time, report);
    published.telemetry = vehicle_.latest_telemetry();
    const MissionTick tick = mission.step(published.time, published.telemetry);
    apply(tick.command, tick.request, vehicle_);
    if (observer && published.telemetry) observer(tick.leg, *published.telemetry, tick.status);
    if (bus_ != nullptr) {
      published.command = tick.command;
      published.request = tick.request;
      published.leg = tick.leg;
      published.status = tick.status;
      bus_->ticks.publish(published);
      for (; logged < mission.report().log.size(); ++logged) {
        const MissionLogEntry& entry = mission.report().log[logged];
        bus_->log.publish(MissionLogLine{entry.time, entry.what});
      }
    }
    exchange_plans(mission, published.time, report);
  }
  std::sort(lateness.begin(), lateness.end());
  report.ticks = lateness.size();
  report.lateness_p50 = quantile(lateness, 0.5);
  report.lateness_p99 = quantile(lateness, 0.99);
  report.lateness_max = lateness.empty() ? 0.0 : lateness.back();
  return report;
}

}  // namespace tava
