#include "tava/scenario/tuning.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tava/core/error.hpp"

namespace tava {
namespace {

TEST(Tuning, AnEmptyFileIsEveryDefault) {
  const Tuning tuning = parse_tuning("# nothing tuned\n", "t.yaml");
  EXPECT_EQ(tuning.loop.realtime_priority, ControlLoopConfig{}.realtime_priority);
  EXPECT_EQ(tuning.recorder.queue, RecorderConfig{}.queue);
  EXPECT_EQ(tuning.mission.plan_deadline, MissionConfig{}.plan_deadline);
  EXPECT_EQ(tuning.sim.time_step, SimConfig{}.time_step);
}

TEST(Tuning, ReadsEverySectionAndKeepsTheRestAtDefaults) {
  const Tuning tuning = parse_tuning(
      "loop: {realtime_priority: 0}\n"
      "recorder: {queue: 4096, drain_period: 0.2, chunk_size: 65536, zstd_level: 5}\n"
      "mission: {fault_hold_seconds: 2, plan_deadline: 10}\n"
      "executor: {telemetry_timeout: 0.3}\n"
      "follower:\n"
      "  acceptance_radius: 0.3\n"
      "  require_view_on_target: false\n"
      "  position: {elevation: {proportional: 0.3, integral: 0.01}}\n"
      "  contact_feedback: {max_sweeps: 50}\n"
      "sim: {gust_rate: 0.1, gimbal_min_pitch: -1.0}\n",
      "t.yaml");
  EXPECT_EQ(tuning.loop.realtime_priority, 0);
  EXPECT_EQ(tuning.recorder.queue, 4096U);
  EXPECT_EQ(tuning.recorder.drain_period, 0.2);
  EXPECT_EQ(tuning.recorder.mcap.chunk_size, 65536U);
  EXPECT_EQ(tuning.recorder.mcap.zstd_level, 5);
  EXPECT_EQ(tuning.mission.fault_hold_seconds, 2.0);
  EXPECT_EQ(tuning.mission.plan_deadline, 10.0);
  EXPECT_EQ(tuning.mission.executor.telemetry_timeout, 0.3);
  const PathFollowerConfig& follower = tuning.mission.executor.follower;
  EXPECT_EQ(follower.acceptance_radius, 0.3);
  EXPECT_FALSE(follower.require_view_on_target);
  EXPECT_EQ(follower.position.elevation.proportional, 0.3);
  EXPECT_EQ(follower.position.elevation.integral, 0.01);
  EXPECT_EQ(follower.position.length.proportional,
            PositionControlConfig{}.length.proportional);  // untouched
  EXPECT_EQ(follower.contact_feedback.max_sweeps, 50);
  EXPECT_EQ(tuning.sim.gust_rate, 0.1);
  EXPECT_EQ(tuning.sim.gimbal_min_pitch, -1.0);
  EXPECT_EQ(tuning.sim.response_time, SimConfig{}.response_time);
}

// Each bad file names the file, the line and the key; nothing is half-read.
TEST(Tuning, BadFilesAreRefusedAtTheirLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"loop: {realtime_prority: 3}\n",
       "t.yaml:1: key 'loop.realtime_prority': unknown key (did you mean 'realtime_priority'?)"},
      {"loops: {}\n", "t.yaml:1: key 'loops': unknown key"},
      {"mission:\n  plan_deadline: -1\n", "t.yaml:2: key 'mission.plan_deadline'"},
      {"mission:\n  plan_deadline: soon\n", "t.yaml:2: key 'mission.plan_deadline'"},
      {"recorder: {zstd_level: 40}\n", "t.yaml:1: key 'recorder.zstd_level'"},
      {"recorder: {queue: 0}\n", "t.yaml:1: key 'recorder.queue'"},
      {"follower:\n  position:\n    length: 0.3\n", "t.yaml:3: key 'follower.position.length'"},
      {"follower: {require_view_on_target: maybe}\n", "key 'follower.require_view_on_target'"},
      {"sim: {time_step: 0}\n", "t.yaml:1: key 'sim.time_step'"},
      {"sim: {seed: 3}\n", "key 'sim.seed': unknown key"},  // the --seed option's
      {"- loop\n", "t.yaml:1"},
      {"loop: {realtime_priority: 1}\nloop: {}\n", "t.yaml:2: key 'loop': written twice"},
  };
  for (const auto& [text, expected] : cases) {
    try {
      parse_tuning(text, "t.yaml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos)
          << "got: " << error.what() << "\nexpected: " << expected;
    }
  }
  EXPECT_THROW(load_tuning("/no/such/tuning.yaml"), InputError);
}

// docs/formats.md carries the reference table as the code writes it: every key, its default.
TEST(Tuning, TheFormatsDocumentListsEveryKeyWithItsDefault) {
  std::ifstream in(std::string(TAVA_SOURCE_DIR) + "/docs/formats.md");
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(tuning_reference()), std::string::npos)
      << "docs/formats.md, \"Tuning files\", should hold:\n"
      << tuning_reference();
}

}  // namespace
}  // namespace tava
