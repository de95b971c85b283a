#include "tava/runtime/planning_worker.hpp"

#include <spdlog/spdlog.h>

#include <exception>

namespace tava {

PlanningWorker::PlanningWorker(MissionPlanner& planner)
    : planner_(planner), thread_([this] { run(); }) {}

PlanningWorker::~PlanningWorker() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    if (working_) {
      cancelled_ = true;
      stop_ = true;
    }
  }
  changed_.notify_all();
  thread_.join();
}

bool PlanningWorker::submit(const PlanRequest& request) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (job_ || working_) return false;
    job_ = request;
    answer_.reset();
  }
  changed_.notify_all();
  return true;
}

std::optional<PlanAnswer> PlanningWorker::take_answer() {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::optional<PlanAnswer> answer = std::move(answer_);
  answer_.reset();
  return answer;
}

void PlanningWorker::cancel() {
  const std::lock_guard<std::mutex> lock(mutex_);
  job_.reset();  // not yet taken: never started
  answer_.reset();
  if (working_) {
    cancelled_ = true;
    stop_ = true;
  }
}

bool PlanningWorker::busy() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return job_.has_value() || working_;
}

void PlanningWorker::wait() const {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return !job_ && !working_; });
}

void PlanningWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return stopping_ || job_.has_value(); });
    if (stopping_) return;
    const PlanRequest request = std::move(*job_);
    job_.reset();
    working_ = true;
    cancelled_ = false;
    stop_ = false;
    lock.unlock();
    PlanAnswer answer;
    try {
      answer = tava::answer(planner_, request, stop_);
    } catch (const std::exception& error) {
      // Anything else the planner throws is a plan that did not happen, not a crash of the loop.
      spdlog::error("planning '{}' failed: {}", request.task, error.what());
      answer.id = request.id;
      answer.reason = std::string("planning failed: ") + error.what();
    }
    lock.lock();
    working_ = false;
    if (!cancelled_) answer_ = std::move(answer);
    cancelled_ = false;
    changed_.notify_all();
  }
}

}  // namespace tava
