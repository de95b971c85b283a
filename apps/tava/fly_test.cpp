// `tava fly` and `tava plan`: their reports on small cases, and their errors.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.hpp"

namespace {

using tava::cli_test::kSource;

using tava::cli_test::CliTest;
using tava::cli_test::CommandResult;
using tava::cli_test::read_file;

const std::string kLab = kSource + "/scenarios/motion-lab.yaml";

// A tether twice as taut as the prior: the free-body estimate finds it, and the two-ended
// model then localizes within centimetres, where the half-catenary is off by decimetres.
TEST_F(CliTest, FlyEstimatesTheTensionAndLocalizesWithIt) {
  const std::string path = (work_ / "far.txt").string();
  {
    std::ofstream out(path);
    out << "0 0 2.15\n2.12 -2.12 1.65\n";
  }
  const auto hold_of = [&](const std::string& model) {
    const CommandResult result =
        tava("fly --scenario " + kLab + " --path " + path + " --localization " + model +
             " --sim-tension 0.4 --hold 12 --settle 8 --seed 2");
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return nlohmann::json::parse(result.out);
  };
  const nlohmann::json two_ended = hold_of("two-ended");
  EXPECT_NEAR(two_ended["tension_n"]["estimated"].get<double>(), 0.4, 0.02);
  EXPECT_DOUBLE_EQ(two_ended["tension_n"]["simulated"].get<double>(), 0.4);
  ASSERT_TRUE(two_ended["hold"].is_object());
  EXPECT_DOUBLE_EQ(two_ended["hold"]["settle_s"].get<double>(), 8.0);
  EXPECT_NEAR(two_ended["hold"]["duration_s"].get<double>(), 4.0, 0.1);
  EXPECT_LT(two_ended["hold"]["localization_error_m"].get<double>(), 0.03);
  const nlohmann::json half = hold_of("catenary");
  EXPECT_GT(half["hold"]["localization_error_m"].get<double>(), 0.1);
}

// One waypoint: the UAV flies there from the take-off and holds. The path has no leg, so the
// on-path figures are empty and the hold tells where it stayed.
TEST_F(CliTest, FlyHoldsAtASingleWaypoint) {
  const std::string path = (work_ / "hold.txt").string();
  std::ofstream(path) << "# hold here\n2.12 -2.12 1.65\n";
  const CommandResult result =
      tava("fly --scenario " + kLab + " --path " + path + " --hold 6 --settle 3 --seed 2");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_TRUE(json["completed"].get<bool>()) << json["reason"];
  EXPECT_EQ(json["waypoints"], 1);
  EXPECT_EQ(json["waypoints_reached"], 1);
  EXPECT_EQ(json["duration_s"].get<double>(), 0.0);
  EXPECT_EQ(json["cross_track_error_m"]["max"].get<double>(), 0.0);
  EXPECT_EQ(json["collisions"], 0);
  EXPECT_EQ(json["contacts"]["planned_max"], 0);
  ASSERT_TRUE(json["hold"].is_object());
  EXPECT_NEAR(json["hold"]["duration_s"].get<double>(), 3.0, 0.1);
  EXPECT_LT(json["hold"]["position_error_m"].get<double>(), 0.2);
}

TEST_F(CliTest, FlyReportsTheFlightAgainstGroundTruth) {
  const std::string trace = (work_ / "trace.csv").string();
  const CommandResult result =
      tava("fly --scenario " + kLab + " --path " + kSource +
           "/scenarios/paths/motion-lab/path2-3m.txt --seed 3 --hold 2 --trace " + trace);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_TRUE(json["completed"].get<bool>()) << json["reason"];
  EXPECT_EQ(json["outcome"], "completed");
  EXPECT_EQ(json["waypoints"], 2);
  EXPECT_EQ(json["waypoints_reached"], 2);
  EXPECT_EQ(json["primitive"], "position");
  EXPECT_EQ(json["localization"], "two-ended");
  // The free-body estimate of the tension finds the simulator's (0.19 N by default).
  EXPECT_NEAR(json["tension_n"]["estimated"].get<double>(), 0.19, 0.02);
  EXPECT_GT(json["tension_n"]["samples"].get<int>(), 20);
  EXPECT_GT(json["duration_s"].get<double>(), 5.0);
  const double mean = json["cross_track_error_m"]["mean"].get<double>();
  EXPECT_GT(mean, 0.0);
  EXPECT_LE(mean, json["cross_track_error_m"]["max"].get<double>());
  EXPECT_GT(json["localization_error_m"]["mean"].get<double>(), 0.0);
  EXPECT_EQ(json["collisions"], 0);
  EXPECT_EQ(json["contacts"]["planned_max"], 0);
  ASSERT_TRUE(json["hold"].is_object());
  EXPECT_GE(json["hold"]["duration_s"].get<double>(), 2.0);
  EXPECT_EQ(json["events"][0]["kind"], "take_off_done");
  EXPECT_NE(read_file(trace).find("time_s,true_x"), std::string::npos);
  // Deterministic for a seed.
  const CommandResult again = tava("fly --scenario " + kLab + " --path " + kSource +
                                   "/scenarios/paths/motion-lab/path2-3m.txt --seed 3 --hold 2");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["cross_track_error_m"], json["cross_track_error_m"]);
}

// A shipped two-contact path flies without touching the shaft, with both contacts
// wrapped and contact feedback on (about 0.3 s in Release).
TEST_F(CliTest, FlyTwoContactPathWithoutCollision) {
  const CommandResult result =
      tava("fly --scenario " + kSource + "/scenarios/iros-column.yaml --path " + kSource +
           "/scenarios/paths/iros-column/two-contacts.txt --seed 1");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_TRUE(json["completed"].get<bool>()) << json["reason"];
  EXPECT_TRUE(json["contact_feedback"].get<bool>());
  EXPECT_DOUBLE_EQ(json["wander_radius_m"].get<double>(), 0.2);
  EXPECT_EQ(json["contacts"]["planned_max"], 2);
  EXPECT_GE(json["contacts"]["formed"].get<int>(), 2);
  EXPECT_EQ(json["collisions"], 0);
}

TEST_F(CliTest, FlyRejectsBadPathsAndOptions) {
  const std::string empty = write("empty.txt", "# no waypoint\n").string();
  CommandResult result = tava("fly --scenario " + kLab + " --path " + empty);
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_NE(result.err.find("empty.txt: no waypoints"), std::string::npos) << result.err;
  const std::string words = write("words.txt", "0 0 1.5\n1 one 1.5\n").string();
  result = tava("fly --scenario " + kLab + " --path " + words);
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_NE(result.err.find("words.txt:2"), std::string::npos) << result.err;
  const std::string floor = write("floor.txt", "0 0 1.5\n1 0 0.1\n").string();
  result = tava("fly --scenario " + kLab + " --path " + floor);
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_NE(result.err.find("floor.txt:2"), std::string::npos) << result.err;
  const std::string fine = write("fine.txt", "0 0 1.5\n1 0 1.5\n").string();
  EXPECT_EQ(tava("fly --scenario " + kLab + " --path " + fine + " --primitive sideways").exit_code,
            2);
  EXPECT_EQ(tava("fly --scenario " + kLab).exit_code, 2);
  EXPECT_EQ(tava("fly --scenario " + kLab + " --path " + fine + " --wander-radius -0.1").exit_code,
            2);
  EXPECT_EQ(tava("fly --scenario " + kLab + " --path " + fine + " --wander-radius 2").exit_code, 2);
}

// The pillar room with one task behind the pillar.
std::string small_room() {
  return tava::cli_test::pillar_room(
      "small-room", "",
      "  - {name: inspect, affordance: reachability, point: [3.2, 1.5, 0.3], heading_deg: 180}\n");
}

TEST_F(CliTest, PlanChoosesAViewpointAndASafePath) {
  const std::string scenario = write("room.yaml", small_room()).string();
  const CommandResult result = tava("plan --scenario " + scenario + " --task inspect");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["task"]["name"], "inspect");
  const double risk = json["risk"].get<double>();
  EXPECT_GT(risk, 0.0);
  EXPECT_LT(risk, 1.0);
  // The breakdown (the formula on the planned path) and the search agree.
  EXPECT_NEAR(risk, json["field_risk"].get<double>(), 1e-9);
  EXPECT_NEAR(json["utility"].get<double>(), json["reward"].get<double>() / risk, 1e-9);
  ASSERT_FALSE(json["path"].empty());
  EXPECT_EQ(json["elements"].size(), 7U);
  for (const nlohmann::json& waypoint : json["path"]) {
    EXPECT_EQ(waypoint["element_risk"].size(), 7U);
    EXPECT_LE(waypoint["static_length"].get<double>() + waypoint["effective_length"].get<double>(),
              8.0);
  }
  for (const nlohmann::json& alternative : json["alternatives"]) {
    EXPECT_LE(alternative["utility"].get<double>(), json["utility"].get<double>());
  }
  EXPECT_GT(json["search"]["expanded_states"].get<int>(), 0);
}

TEST_F(CliTest, PlanErrors) {
  const std::string scenario = write("room.yaml", small_room()).string();
  EXPECT_EQ(tava("plan --scenario " + scenario + " --task nothing").exit_code, 3);
  // A start inside the pillar: no safe plan.
  const CommandResult inside =
      tava("plan --scenario " + scenario + " --task inspect --start 2,1.5,1");
  EXPECT_EQ(inside.exit_code, 4);
  EXPECT_NE(inside.err.find("start"), std::string::npos) << inside.err;
  EXPECT_EQ(tava("plan --scenario " + scenario + " --task inspect --start 2,1").exit_code, 2);
}

}  // namespace
