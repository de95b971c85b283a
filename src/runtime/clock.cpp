#include "tava/runtime/clock.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace tava {

WallClock::WallClock(double speed) : start_(std::chrono::steady_clock::now()), speed_(speed) {
  if (!(speed > 0.0) || !std::isfinite(speed)) {
    throw std::invalid_argument("WallClock: the speed must be finite and positive");
  }
}

double WallClock::now() const {
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start_;
  return wall.count() * speed_;
}

void WallClock::sleep_until(double time) {
  const auto wake = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(time / speed_));
  std::this_thread::sleep_until(wake);
}

void SimulatedClock::sleep_until(double time) { now_ = std::max(now_, time); }

}  // namespace tava
