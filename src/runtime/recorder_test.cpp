#include "tava/runtime/recorder.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "assist/mission_test_support.hpp"
#include "io/mcap_test_support.hpp"
#include "runtime/runtime_test_support.hpp"
#include "tava/core/error.hpp"
#include "tava/runtime/live_channels.hpp"

namespace tava {
namespace {

using test_support::FixedRoutes;
using test_support::Flight;
using test_support::read_mcap;
using test_support::ReadMcap;

const std::map<std::string, std::vector<Vec3>> kRecordedRoutes = {
    {"north", {Vec3(0.0, 1.0, 1.5), Vec3(0.0, 2.0, 1.8)}}};

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("tava_recorder_" + name + ".mcap");
}

// A whole mission in simulated time, recorded: every tick, line and answer is in the file on
// its channel, each message is JSON, and no time goes back.
TEST(Recorder, RecordsEveryTickLineAndAnswerOfAFlight) {
  Flight flight;
  FixedRoutes routes(kRecordedRoutes);
  MissionExecutive mission(flight.sim.limits(), flight.sim.telemetry_period(), flight.config,
                           {"north"});
  SimulatedClock clock;
  PlanningWorker worker(routes);
  LiveBus bus;
  const auto ticks = bus.ticks.subscribe(100000);
  const auto plans = bus.plans.subscribe(100);
  const auto path = scratch("flight");
  Recorder recorder(path, bus, {{"scenario.yaml", "application/yaml", "name: test\n"}});
  ControlLoopConfig config;
  config.commands = {{1.0, {OperatorCommandKind::kHold, false}},
                     {2.0, {OperatorCommandKind::kGo, false}}};
  ControlLoop loop(clock, flight.sim, worker, config, &bus);
  const LoopReport timing = loop.run(mission, test_support::stepping(flight.sim));
  const RecordingReport report = recorder.finish();
  ASSERT_EQ(mission.report().outcome, MissionOutcome::kCompleted) << mission.report().reason;
  EXPECT_TRUE(report.error.empty()) << report.error;
  EXPECT_EQ(report.dropped, 0U);

  // What the loop published, as the channels' messages.
  std::size_t expected = mission.report().log.size() + timing.commands.size();
  for (const ControlTick& tick : ticks->drain()) expected += messages_of(tick).size();
  const std::vector<PlannedRoute> taken = plans->drain();
  ASSERT_EQ(taken.size(), 1U);  // the transit; the return retraces the flown path
  EXPECT_EQ(taken[0].task, "north");
  for (const PlannedRoute& plan : taken) expected += messages_of(plan).size();

  const ReadMcap read = read_mcap(path.string());
  EXPECT_EQ(read.messages.size(), expected);
  EXPECT_EQ(report.messages, expected);
  EXPECT_EQ(read.statistics_messages, expected);
  EXPECT_EQ(report.bytes, std::filesystem::file_size(path));
  EXPECT_EQ(read.attachments.at("scenario.yaml"), "name: test\n");
  std::set<std::string> topics;
  for (const auto& [id, topic] : read.channels) topics.insert(topic);
  for (const ChannelSpec& channel : live_channels()) EXPECT_EQ(topics.count(channel.topic), 1U);

  std::uint64_t last = 0;
  std::map<std::string, std::size_t> per_topic;
  for (const test_support::ReadMessage& message : read.messages) {
    EXPECT_GE(message.log_time, last);
    last = message.log_time;
    EXPECT_TRUE(nlohmann::json::accept(message.data)) << message.data;
    ++per_topic[read.channels.at(message.channel)];
  }
  EXPECT_EQ(per_topic["/log"], mission.report().log.size());
  EXPECT_EQ(per_topic["/mission/commands"], 2U);
  EXPECT_EQ(per_topic["/telemetry"], timing.ticks);
  EXPECT_GT(per_topic["/tf"], 0U);
  EXPECT_EQ(per_topic["/tf"], per_topic["/uav/pose_estimate"]);
  EXPECT_EQ(per_topic["/plan"], 1U);
  EXPECT_EQ(per_topic["/plan/report"], 1U);
  std::filesystem::remove(path);
}

// The bus published in the loop's order (answers and truth, the tick, its log line and plan)
// while the recorder drains as often as it can: whatever the interleaving, every message is
// written once and no time goes back.
TEST(Recorder, TimesNeverGoBackHoweverTheDrainsInterleave) {
  const auto path = scratch("interleaved");
  LiveBus bus;
  RecorderConfig config;
  config.drain_period = 0.0001;
  std::size_t expected = 0;
  {
    Recorder recorder(path, bus, {}, {}, config);
    for (int n = 0; n < 3000; ++n) {
      const double time = 0.05 * n;
      if (n % 7 == 0) {
        bus.answers.publish(AnsweredCommand{time, OperatorCommand(OperatorCommandKind::kHold), {}});
        ++expected;
      }
      bus.truth.publish(UavTruth{time, Vec3::Zero(), Eigen::Quaterniond::Identity(), {}});
      ControlTick tick;
      tick.time = time;
      bus.ticks.publish(tick);
      bus.log.publish(MissionLogLine{time, "line"});
      if (n % 11 == 0) {
        PlannedRoute plan{time, "task", {}};
        bus.plans.publish(plan);
        expected += messages_of(plan).size();
      }
      expected += 2 + messages_of(tick).size() + 1;  // truth's two, the tick's, the line
    }
    const RecordingReport report = recorder.finish();
    EXPECT_EQ(report.dropped, 0U);
    EXPECT_EQ(report.messages, expected);
  }
  const ReadMcap read = read_mcap(path.string());
  ASSERT_EQ(read.messages.size(), expected);
  for (std::size_t n = 1; n < read.messages.size(); ++n) {
    ASSERT_GE(read.messages[n].log_time, read.messages[n - 1].log_time) << n;
  }
  std::filesystem::remove(path);
}

TEST(Recorder, AnUnwritablePathIsRefusedBeforeAnythingFlies) {
  LiveBus bus;
  EXPECT_THROW(Recorder("/nonexistent-folder/r.mcap", bus, {}), UsageError);
}

// A disk that fills in flight (a file size limit stands in for it) stops the recording with an
// error; the bus goes on taking the loop's messages.
TEST(Recorder, AFullDiskStopsTheRecordingNotThePublisher) {
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails
  rlimit limited = saved;
  limited.rlim_cur = 64 * 1024;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  const auto path = scratch("full");
  LiveBus bus;
  RecorderConfig config;
  config.mcap.chunk_size = 4096;
  config.mcap.zstd_level = 1;
  RecordingReport report;
  {
    Recorder recorder(path, bus, {}, {}, config);
    for (int i = 0; i < 20000; ++i) {
      ControlTick tick;
      tick.time = 0.05 * i;
      bus.ticks.publish(tick);  // never waits, whatever the recorder's state
    }
    report = recorder.finish();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  EXPECT_NE(report.error.find(path.string()), std::string::npos) << report.error;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tava
