// `tava viewpoints`: the reward of views over a shipped scenario, and its errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.hpp"

namespace {

using tava::cli_test::kIndoor;

using tava::cli_test::CliTest;
using tava::cli_test::CommandResult;
using tava::cli_test::read_file;

TEST_F(CliTest, ViewpointsRanksFreeVisibleViewsOfATask) {
  const std::string figure = (work_ / "reward.svg").string();
  const CommandResult result = tava("viewpoints --scenario " + kIndoor +
                                    " --task grasp-sensor --limit 50 --figure " + figure);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["task"]["name"], "grasp-sensor");
  EXPECT_EQ(json["task"]["affordance"], "manipulability");
  EXPECT_EQ(json["study"]["viewpoints"].size(), 30U);
  EXPECT_DOUBLE_EQ(json["study"]["study_radius_m"].get<double>(), 1.5);
  ASSERT_EQ(json["candidates"].size(), 50U);
  EXPECT_GT(json["candidate_count"].get<int>(), 50);
  double previous = 2.0;
  for (const nlohmann::json& candidate : json["candidates"]) {
    const double reward = candidate["reward"].get<double>();
    EXPECT_GT(reward, 0.0);
    EXPECT_LE(reward, previous);  // best first
    previous = reward;
    EXPECT_GE(candidate["distance_m"].get<double>(), json["band_m"][0].get<double>());
    EXPECT_LE(candidate["distance_m"].get<double>(), json["band_m"][1].get<double>());
  }
  EXPECT_DOUBLE_EQ(json["candidates"][0]["reward"].get<double>(), 1.0);
  EXPECT_EQ(json["candidates"][0]["manifold"], 1);
  for (const char* reason : {"outside_band", "below_ground", "blocked", "no_line_of_sight"}) {
    EXPECT_TRUE(json["rejections"].contains(reason)) << reason;
  }
  EXPECT_NE(read_file(figure).find("viewpoint reward"), std::string::npos);
}

TEST_F(CliTest, ViewpointsRefusesUnknownTasksAndScenariosWithoutAStudy) {
  const CommandResult unknown = tava("viewpoints --scenario " + kIndoor + " --task juggle");
  EXPECT_EQ(unknown.exit_code, 3);
  EXPECT_NE(unknown.err.find("pass-gap, grasp-sensor"), std::string::npos) << unknown.err;

  const auto scenario = write("nostudy.yaml", R"(name: no-study
map:
  bounds: {min: [0, 0, 0], max: [2, 2, 2]}
  resolution: 0.1
ugv: {position: [0.5, 0.5, 0]}
tasks:
  - {name: look, affordance: reachability, point: [1, 1, 0.5]}
)");
  const CommandResult no_study =
      tava("viewpoints --scenario " + scenario.string() + " --task look");
  EXPECT_EQ(no_study.exit_code, 3);
  EXPECT_NE(no_study.err.find("viewpoint_study"), std::string::npos) << no_study.err;
}

TEST_F(CliTest, ViewpointsSaysSoWhenNoViewSeesTheTask) {
  // The task sits in a closed box: every voxel in the band is hidden or blocked (exit 4).
  const auto scenario = write("boxed.yaml", R"(name: boxed
map:
  bounds: {min: [0, 0, 0], max: [4, 4, 3]}
  resolution: 0.1
  objects:
    - {name: lid, box: {center: [2, 2, 1.05], size: [1.0, 1.0, 0.1]}}
    - {name: wall-1, box: {center: [1.55, 2, 0.5], size: [0.1, 1.0, 1.0]}}
    - {name: wall-2, box: {center: [2.45, 2, 0.5], size: [0.1, 1.0, 1.0]}}
    - {name: wall-3, box: {center: [2, 1.55, 0.5], size: [1.0, 0.1, 1.0]}}
    - {name: wall-4, box: {center: [2, 2.45, 0.5], size: [1.0, 0.1, 1.0]}}
    - {name: base, box: {center: [2, 2, 0.05], size: [1.0, 1.0, 0.1]}}
ugv: {position: [0.5, 0.5, 0]}
tasks:
  - {name: inside, affordance: reachability, point: [2, 2, 0.5]}
viewpoint_study:
  viewpoints: )" + std::string(TAVA_SOURCE_DIR) +
                                                R"(/data/viewpoint-study/viewpoints.csv
  trials: )" + std::string(TAVA_SOURCE_DIR) + R"(/data/viewpoint-study/trials.csv
)");
  const CommandResult result =
      tava("viewpoints --scenario " + scenario.string() + " --task inside");
  EXPECT_EQ(result.exit_code, 4) << result.err;
  EXPECT_NE(result.err.find("sees it"), std::string::npos) << result.err;
}

}  // namespace
