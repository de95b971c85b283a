// Plans off the control loop: one thread that answers the mission's plan requests with a
// MissionPlanner, one at a time, so that a plan taking seconds never delays a control tick.
#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "tava/assist/mission.hpp"

namespace tava {

class PlanningWorker {
 public:
  // `planner` must outlive the worker and is only used from its thread.
  explicit PlanningWorker(MissionPlanner& planner);
  ~PlanningWorker();  // cancels the plan under way and joins the thread
  PlanningWorker(const PlanningWorker&) = delete;
  PlanningWorker& operator=(const PlanningWorker&) = delete;

  // Starts planning `request`; false (and nothing changes) while another is under way.
  bool submit(const PlanRequest& request);
  // The answer to the last request, once it is there (each answer is taken once).
  std::optional<PlanAnswer> take_answer();
  // Asks the plan under way to stop (its planner's stop flag) and drops its answer; the worker
  // takes new requests once the planner has returned.
  void cancel();
  // A request taken and not yet answered (or cancelled and not yet returned).
  bool busy() const;
  // Blocks until the worker is not busy: for simulated time, where the clock waits for plans.
  void wait() const;

 private:
  void run();

  MissionPlanner& planner_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::optional<PlanRequest> job_;    // taken by the thread
  std::optional<PlanAnswer> answer_;  // left for take_answer
  bool working_ = false;              // the thread is inside plan_to
  bool cancelled_ = false;            // drop the answer of the plan under way
  std::atomic<bool> stop_{false};     // the planner's stop flag for the plan under way
  bool stopping_ = false;
  std::thread thread_;  // last: it starts once the state above exists
};

}  // namespace tava
