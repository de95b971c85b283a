// The control loop's clock: seconds since the loop started, on the wall (at a speed-up, for
// watching a simulated mission), or simulated (as fast as the loop runs, for tests and batch
// runs: time stands still while the loop waits for a plan, so a seed gives the same flight).
#pragma once

#include <chrono>

namespace tava {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now() const = 0;
  // Returns at `time`, or at once when it has passed.
  virtual void sleep_until(double time) = 0;
  // True when time moves only as the loop moves it: the loop then waits for planning.
  virtual bool simulated() const = 0;
};

// Steady wall time since construction, times `speed` (2: a simulated second every half second).
class WallClock final : public Clock {
 public:
  explicit WallClock(double speed = 1.0);  // throws std::invalid_argument unless 0 < speed
  double now() const override;
  void sleep_until(double time) override;
  bool simulated() const override { return false; }

 private:
  std::chrono::steady_clock::time_point start_;
  double speed_;
};

// Time that jumps to wherever the loop sleeps until.
class SimulatedClock final : public Clock {
 public:
  double now() const override { return now_; }
  void sleep_until(double time) override;
  bool simulated() const override { return true; }

 private:
  double now_ = 0.0;
};

}  // namespace tava
