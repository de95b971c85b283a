#include "tava/runtime/clock.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>

namespace tava {
namespace {

TEST(SimulatedClock, JumpsToWhereItSleepsAndNeverBack) {
  SimulatedClock clock;
  EXPECT_TRUE(clock.simulated());
  EXPECT_EQ(clock.now(), 0.0);
  clock.sleep_until(2.5);
  EXPECT_EQ(clock.now(), 2.5);
  clock.sleep_until(1.0);  // passed already: returns at once
  EXPECT_EQ(clock.now(), 2.5);
}

TEST(WallClock, RunsAtItsSpeed) {
  WallClock clock(10.0);  // ten clock seconds per wall second
  EXPECT_FALSE(clock.simulated());
  const auto start = std::chrono::steady_clock::now();
  clock.sleep_until(0.5);
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  EXPECT_GE(clock.now(), 0.5);
  EXPECT_GE(wall.count(), 0.045);  // 0.5 clock seconds are 50 ms on the wall
  EXPECT_THROW(WallClock(0.0), std::invalid_argument);
  EXPECT_THROW(WallClock(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace tava
