// What the runtime's tests share: a planner's slow work, and the world step of a loop that flies
// the simulator.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

#include "tava/sim/tethered_uav_sim.hpp"

namespace tava::test_support {

// Waits `seconds` of wall time in 1 ms steps, as a long plan would; true when `stop` ended it
// first.
inline bool wait_unless_stopped(double seconds, const std::atomic<bool>& stop) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (stop.load()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// ControlLoop::run's world step: the simulator advances one telemetry period; its time.
inline std::function<double()> stepping(TetheredUavSim& sim) {
  return [&sim] {
    sim.advance();
    return sim.time();
  };
}

}  // namespace tava::test_support
