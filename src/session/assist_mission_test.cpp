#include "tava/session/assist_mission.hpp"

#include <gtest/gtest.h>

#include <string>

#include "session/session_test_support.hpp"

namespace tava {
namespace {

using test_support::indoor_setup;

AssistSettings pass_gap() {
  AssistSettings settings;
  settings.tasks = {"pass-gap"};
  settings.viewpoints = {{"pass-gap", Vec3(3.35, 1.95, 1.05)}};
  settings.view_hold = 2.0;
  return settings;
}

TEST(AssistMission, FliesTheMissionAndReportsItAgainstGroundTruth) {
  const AssistResult result = fly_assist_mission(indoor_setup(), pass_gap());
  const nlohmann::json& report = result.report;
  EXPECT_EQ(result.exit_code, ExitCode::kOk) << result.reason;
  EXPECT_EQ(report["outcome"], "completed");
  EXPECT_EQ(report["tasks_served"], nlohmann::json::array({"pass-gap"}));
  EXPECT_TRUE(report["landed"].get<bool>());
  EXPECT_EQ(report["collisions"], 0);
  ASSERT_EQ(report["legs"].size(), 2U);  // there and back
  EXPECT_EQ(report["legs"][0]["kind"], "transit");
  EXPECT_EQ(report["legs"][1]["kind"], "return");
  EXPECT_EQ(report["plans"].size(), 1U);
  EXPECT_GT(report["simulated_s"].get<double>(), 2.0);
  EXPECT_TRUE(result.figure.empty());  // not asked for
  EXPECT_NE(result.summary.find("mission completed"), std::string::npos) << result.summary;
}

TEST(AssistMission, ASeedGivesTheSameFlight) {
  AssistSettings settings = pass_gap();
  settings.figure = true;
  const AssistResult first = fly_assist_mission(indoor_setup(), settings);
  const AssistResult second = fly_assist_mission(indoor_setup(), settings);
  EXPECT_EQ(first.report["log"], second.report["log"]);
  EXPECT_EQ(first.report["events"], second.report["events"]);
  EXPECT_EQ(first.figure, second.figure);
  EXPECT_NE(first.figure.find("<svg"), std::string::npos);
}

TEST(AssistMission, ALostLinkEndsInAReturnOnFault) {
  AssistSettings settings = pass_gap();
  settings.outages = {{5.0, 8.0}};  // in the transit, longer than the executor waits
  const AssistResult result = fly_assist_mission(indoor_setup(), settings);
  EXPECT_EQ(result.report["mission_outcome"], "returned_on_fault") << result.reason;
  EXPECT_NE(result.reason.find("no telemetry for"), std::string::npos) << result.reason;
  EXPECT_GT(result.report["telemetry_samples_lost"].get<int>(), 100);
  EXPECT_TRUE(result.report["landed"].get<bool>());
}

TEST(AssistMission, BadInputIsRefusedBeforeAnythingFlies) {
  AssistSettings settings = pass_gap();
  settings.tasks = {"no-such-task"};
  EXPECT_THROW(fly_assist_mission(indoor_setup(), settings), InputError);
  settings = pass_gap();
  settings.viewpoints["pass-gap"] = Vec3(100.0, 0.0, 1.0);
  EXPECT_THROW(fly_assist_mission(indoor_setup(), settings), InputError);
  settings = pass_gap();
  settings.flight.trace = "/no/such/folder/trace.csv";
  EXPECT_THROW(fly_assist_mission(indoor_setup(), settings), UsageError);
}

}  // namespace
}  // namespace tava
