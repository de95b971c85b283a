// `tava plan` where the planner used to fail inside: a start the reel does not see, reels just
// above a floor that forbids contact, the shipped iros-column. Each plans or refuses with exit
// 4 and the reason; none is an internal error (exit 1).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.hpp"

namespace {

using tava::cli_test::kSource;

using tava::cli_test::CliTest;
using tava::cli_test::CommandResult;

TEST_F(CliTest, AStartTheReelDoesNotSeeIsRefusedWithTheReason) {
  const CommandResult result =
      tava("plan --scenario " + kSource +
           "/scenarios/indoor-mockup.yaml --task grasp-sensor --start 5.0,2.2,1.5");
  EXPECT_EQ(result.exit_code, 4) << result.err;
  EXPECT_NE(result.err.find("does not see the start"), std::string::npos) << result.err;
}

// Its reel stands 0.15 m above a floor that forbids contact. By utility, and to a view straight
// behind the shaft, which the tether reaches only by wrapping its edges.
TEST_F(CliTest, TheShippedIrosColumnPlans) {
  const std::string scenario = kSource + "/scenarios/iros-column.yaml";
  const CommandResult by_utility = tava("plan --scenario " + scenario + " --task behind-column");
  ASSERT_EQ(by_utility.exit_code, 0) << by_utility.err;
  EXPECT_GE(nlohmann::json::parse(by_utility.out)["path"].size(), 1U);
  const CommandResult behind =
      tava("plan --scenario " + scenario + " --task behind-column --viewpoint 2.5,1.65,1.0");
  ASSERT_EQ(behind.exit_code, 0) << behind.err;
  EXPECT_GE(nlohmann::json::parse(behind.out)["max_contacts"].get<int>(), 1);
}

TEST_F(CliTest, ReelsJustAboveAFloorThatForbidsContactPlan) {
  for (const std::string height : {"0.0", "0.05", "0.1"}) {
    SCOPED_TRACE(height);
    const std::string scenario =
        write("low-reel.yaml",
              "name: low-reel\n"
              "map:\n"
              "  bounds: {min: [0, 0, -0.1], max: [6, 4, 2.5]}\n"
              "  resolution: 0.1\n"
              "  objects:\n"
              "    - {name: floor, ground: {height: 0.0}}\n"
              "    - {name: column, box: {center: [3, 2, 1.2], size: [0.4, 0.4, 2.4]},\n"
              "       tether_contact: true}\n"
              "ugv: {position: [1, 2, 0], yaw_deg: 0, reel_offset: [0, 0, " +
                  height +
                  "]}\n"
                  "uav: {radius: 0.3, max_tether_length: 10}\n"
                  "tasks:\n"
                  "  - {name: look, affordance: manipulability, point: [4.5, 2, 0.8],\n"
                  "     heading_deg: 180}\n"
                  "viewpoint_study:\n"
                  "  viewpoints: " +
                  kSource +
                  "/data/viewpoint-study/viewpoints.csv\n"
                  "  trials: " +
                  kSource + "/data/viewpoint-study/trials.csv\n")
            .string();
    const CommandResult result = tava("plan --scenario " + scenario + " --task look");
    EXPECT_EQ(result.exit_code, 0) << result.err;
  }
}

}  // namespace
