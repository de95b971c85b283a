// `tava assist`: the mission in the simulator on a small room, its faults and its errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.hpp"

namespace {

using tava::cli_test::kIndoor;
using tava::cli_test::kSource;

using tava::cli_test::CliTest;
using tava::cli_test::CommandResult;
using tava::cli_test::read_file;

// A 0.2 m room with a pillar the tether may wrap and a crate it may not, two tasks, and the
// shipped viewpoint study: the planner runs in milliseconds.
std::string assist_room(double tether_length = 8.0) {
  const std::string study = kSource + "/data/viewpoint-study";
  return "name: assist-room\n"
         "map:\n"
         "  bounds: {min: [0, 0, -0.2], max: [5, 4, 2.4]}\n"
         "  resolution: 0.2\n"
         "  objects:\n"
         "    - {name: floor, ground: {height: 0.0}}\n"
         "    - {name: pillar, box: {center: [2.4, 2.0, 1.2], size: [0.4, 0.4, 2.4]},\n"
         "       tether_contact: true}\n"
         "    - {name: crate, box: {center: [3.8, 0.8, 0.3], size: [0.6, 0.6, 0.6]}}\n"
         "ugv:\n"
         "  position: [0.8, 2.0, 0.0]\n"
         "  reel_offset: [0.0, 0.0, 0.2]\n"
         "uav: {radius: 0.2, max_tether_length: " +
         std::to_string(tether_length) +
         "}\n"
         "tasks:\n"
         "  - {name: inspect, affordance: reachability, point: [3.6, 2.0, 0.3], heading_deg: 180}\n"
         "  - {name: lift, affordance: manipulability, point: [3.8, 1.6, 0.3], heading_deg: 90}\n"
         "viewpoint_study:\n"
         "  viewpoints: " +
         study + "/viewpoints.csv\n  trials: " + study + "/trials.csv\n";
}

// On the wall clock (here 50 times real time) the same mission flies with plans on their own
// thread; the report says how late the ticks ran. --duration stops it with the UAV holding.
TEST_F(CliTest, AssistFliesOnTheWallClockAndStopsAtItsDuration) {
  const std::string scenario = write("room.yaml", assist_room()).string();
  CommandResult result =
      tava("assist --scenario " + scenario +
           " --task inspect --viewpoint inspect=2.0,1.0,1.2 --hold 1 --speed 50");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["outcome"], "completed") << json["reason"];
  EXPECT_EQ(json["loop"]["clock"], "wall");
  EXPECT_EQ(json["loop"]["plans"], 1);
  EXPECT_GT(json["loop"]["ticks"].get<int>(), 100);
  EXPECT_GE(json["loop"]["lateness_ms"]["max"].get<double>(),
            json["loop"]["lateness_ms"]["p99"].get<double>());

  result = tava("assist --scenario " + scenario +
                " --task inspect --viewpoint inspect=2.0,1.0,1.2 --duration 6");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["outcome"], "stopped");
  EXPECT_EQ(json["mission_outcome"], "under_way");
  EXPECT_FALSE(json["landed"].get<bool>());
  EXPECT_NEAR(json["simulated_s"].get<double>(), 6.0, 1e-6);
  EXPECT_EQ(json["loop"]["clock"], "simulated");
  EXPECT_NE(json["reason"].get<std::string>().find("duration"), std::string::npos);
}

// `tava run` is the live system without a network: here in simulated time (--speed 0), driven
// by a command script whose answers the report keeps. A bad script flies nothing.
TEST_F(CliTest, RunFollowsACommandScriptAndRefusesABadOne) {
  const std::string scenario = write("room.yaml", assist_room()).string();
  const std::string script = write("commands.yaml",
                                   "commands:\n"
                                   "  - {at: 1, command: hold}\n"
                                   "  - {at: 6, command: hold}\n"
                                   "  - {at: 8, command: return}\n")
                                 .string();
  const std::string out = (work_ / "run.json").string();
  CommandResult result =
      tava("run --scenario " + scenario + " --task inspect --task lift --speed 0 --commands " +
           script + " --out " + out);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  nlohmann::json json = nlohmann::json::parse(read_file(out));
  EXPECT_EQ(json["outcome"], "returned_on_command") << json["reason"];
  EXPECT_TRUE(json["landed"].get<bool>());
  ASSERT_EQ(json["commands"].size(), 3U);
  EXPECT_FALSE(json["commands"][0]["accepted"].get<bool>());  // still taking off at 1 s
  EXPECT_NE(json["commands"][0]["reason"].get<std::string>().find("taking off"), std::string::npos);
  EXPECT_TRUE(json["commands"][1]["accepted"].get<bool>());
  EXPECT_EQ(json["commands"][2]["command"], "return");
  EXPECT_TRUE(json["commands"][2]["accepted"].get<bool>());

  const std::string bad = write("bad.yaml", "commands:\n  - {at: 2, command: hover}\n").string();
  const std::string nothing = (work_ / "nothing.json").string();
  result = tava("run --scenario " + scenario + " --task inspect --commands " + bad + " --out " +
                nothing);
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("bad.yaml:2: key 'commands[0].command': unknown command 'hover'"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(std::filesystem::exists(nothing));
}

// The operator's choices in the indoor mission: a runner-up, another task, and two refusals.
TEST_F(CliTest, RunTakesAssistAndViewpointChoices) {
  const std::string script =
      write("choices.yaml",
            "commands:\n"
            "  - {at: 10, command: choose_viewpoint, runner_up: 1}\n"
            "  - {at: 15, command: assist, task: grasp-sensor}\n"
            "  - {at: 16, command: assist, task: fly-away}\n"
            "  - {at: 17, command: choose_viewpoint, viewpoint: [40, 2, 1]}\n")
          .string();
  const CommandResult result = tava("run --scenario " + kIndoor +
                                    " --task pass-gap --speed 0 --hold 20 --commands " + script);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json report = nlohmann::json::parse(result.out);
  ASSERT_EQ(report["commands"].size(), 4U);
  EXPECT_TRUE(report["commands"][0]["accepted"].get<bool>());
  EXPECT_TRUE(report["commands"][1]["accepted"].get<bool>());
  EXPECT_NE(report["commands"][2]["reason"].get<std::string>().find("no task 'fly-away'"),
            std::string::npos);
  EXPECT_NE(report["commands"][3]["reason"].get<std::string>().find("lies outside the map"),
            std::string::npos);
  EXPECT_EQ(report["tasks_served"], nlohmann::json::array({"grasp-sensor"}));
  EXPECT_EQ(report["outcome"], "completed");  // pass-gap was given up for grasp-sensor
  EXPECT_EQ(report["collisions"], 0);
  // The runner-up's plan ranks the views first, then plans to runner-up 1 as a manual view.
  ASSERT_EQ(report["plans"].size(), 4U);
  EXPECT_EQ(report["plans"][2]["viewpoint"]["position"],
            report["plans"][1]["alternatives"][0]["position"]);
}

// A tuning file sets what no option does (here a take-off timeout too short to climb in); a bad
// one is bad input and nothing flies.
TEST_F(CliTest, ATuningFileSetsTheMissionsSettings) {
  const std::string base = "assist --scenario " + kIndoor + " --task pass-gap --tuning ";
  const std::string hasty = write("hasty.yaml", "executor: {take_off_timeout: 0.5}\n").string();
  const CommandResult tuned = tava(base + hasty);
  const nlohmann::json report = nlohmann::json::parse(tuned.out);
  EXPECT_EQ(report["mission_outcome"], "not_flying") << tuned.err;
  const std::string typo = write("typo.yaml", "executor:\n  take_of_timeout: 0.5\n").string();
  const CommandResult refused = tava(base + typo + " --out " + (work_ / "r.json").string());
  EXPECT_EQ(refused.exit_code, 3);
  EXPECT_NE(refused.err.find("typo.yaml:2: key 'executor.take_of_timeout': unknown key (did you "
                             "mean 'take_off_timeout'?)"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(std::filesystem::exists(work_ / "r.json"));
}

TEST_F(CliTest, AssistServesATaskSequenceThenReturnsAndLands) {
  const std::string scenario = write("room.yaml", assist_room()).string();
  const std::string figure = (work_ / "mission.svg").string();
  const std::string command = "assist --scenario " + scenario +
                              " --task inspect --task lift --viewpoint lift=3.4,1.2,1.4 --hold 2 "
                              "--seed 2 --figure " +
                              figure;
  const CommandResult result = tava(command);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["outcome"], "completed") << json["reason"];
  EXPECT_EQ(json["mission_outcome"], "completed");
  EXPECT_TRUE(json["landed"].get<bool>());
  EXPECT_EQ(json["tasks_served"], nlohmann::json::array({"inspect", "lift"}));
  ASSERT_GE(json["legs"].size(), 3U);
  EXPECT_EQ(json["legs"][0]["kind"], "transit");
  EXPECT_EQ(json["legs"].back()["kind"], "return");
  EXPECT_EQ(json["plans"].size(), 2U);
  // The manual viewpoint is flown to, as the voxel holding it.
  const nlohmann::json& lift = json["plans"][1]["viewpoint"];
  EXPECT_EQ(lift["viewpoint"], "manual");
  EXPECT_NEAR(lift["position"][0].get<double>(), 3.5, 1e-9);
  EXPECT_NEAR(lift["position"][2].get<double>(), 1.3, 1e-9);
  for (const nlohmann::json& leg : json["legs"]) {
    EXPECT_EQ(leg["outcome"], "completed") << leg["kind"];
    EXPECT_GT(leg["waypoints"].get<int>(), 0);
  }
  EXPECT_EQ(json["collisions"], 0);
  EXPECT_EQ(json["contacts"]["forbidden"], 0);
  EXPECT_GE(json["clearance"]["below_tolerance_s"].get<double>(), 0.0);
  EXPECT_NE(result.err.find("mission completed: 2 of 2 tasks served"), std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("0 collisions, 0 forbidden contacts"), std::string::npos) << result.err;
  EXPECT_EQ(json["events"].back()["kind"], "landed");
  EXPECT_NE(read_file(figure).find("</svg>"), std::string::npos);
  // Deterministic for a seed.
  const CommandResult again = tava(command);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["log"], json["log"]);
}

TEST_F(CliTest, AMissionThatTouchesAnObstacleIsUnsafeWhateverTheExecutiveMadeOfIt) {
  // Hover wander of 0.3 m per axis beside the pillar, with 0.2 m between the airframe and the
  // flight tolerance: the airframe touches it.
  const std::string scenario = write("room.yaml", assist_room()).string();
  const CommandResult result = tava("assist --scenario " + scenario +
                                    " --task inspect --viewpoint 2.9,2.0,1.4 --hold 3 "
                                    "--hover-wander 0.3 --seed 1");
  ASSERT_EQ(result.exit_code, 5) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["outcome"], "unsafe");
  const std::string executive = json["mission_outcome"];
  EXPECT_NE(executive, "unsafe");
  EXPECT_TRUE(json["landed"].get<bool>());
  const int collisions = json["collisions"].get<int>();
  EXPECT_GT(collisions, 0);
  // The reason counts them and names what was touched, then gives the executive's own reason.
  const std::string reason = json["reason"];
  EXPECT_EQ(reason.rfind(std::to_string(collisions) + " collision", 0), 0U) << reason;
  EXPECT_NE(reason.find("(pillar)"), std::string::npos) << reason;
  EXPECT_GT(json["clearance"]["below_tolerance_s"].get<double>(), 0.0);
  EXPECT_NE(result.err.find("mission unsafe (executive: " + executive + ")"), std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("s inside the 0.20 m flight tolerance"), std::string::npos)
      << result.err;
}

TEST_F(CliTest, AssistReturnsAndLandsWhenTelemetryIsLost) {
  const std::string scenario = write("room.yaml", assist_room()).string();
  const CommandResult result = tava("assist --scenario " + scenario +
                                    " --task lift --viewpoint 3.4,1.2,1.4 --hold 2 --fault "
                                    "lost-telemetry@6:5");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["outcome"], "returned_on_fault");
  EXPECT_EQ(json["mission_outcome"], "returned_on_fault");
  EXPECT_NE(json["reason"].get<std::string>().find("inputs bad"), std::string::npos)
      << json["reason"];
  EXPECT_TRUE(json["landed"].get<bool>());
  EXPECT_TRUE(json["tasks_served"].empty());
  EXPECT_GT(json["telemetry_samples_lost"].get<int>(), 0);
}

TEST_F(CliTest, AssistErrors) {
  const std::string scenario = write("room.yaml", assist_room()).string();
  const std::string base = "assist --scenario " + scenario + " --task inspect";
  // Bad input (exit 3): an unknown task, a viewpoint off the map or inside an obstacle.
  const CommandResult unknown = tava("assist --scenario " + scenario + " --task fly-away");
  EXPECT_EQ(unknown.exit_code, 3);
  EXPECT_NE(unknown.err.find("fly-away"), std::string::npos) << unknown.err;
  const CommandResult outside = tava(base + " --viewpoint 9,1,1");
  EXPECT_EQ(outside.exit_code, 3);
  EXPECT_NE(outside.err.find("outside the map"), std::string::npos) << outside.err;
  const CommandResult inside = tava(base + " --viewpoint 2.4,2.0,1.0");
  EXPECT_EQ(inside.exit_code, 3);
  EXPECT_NE(inside.err.find("radius"), std::string::npos) << inside.err;
  // Usage (exit 2): malformed options, a viewpoint for a task not flown.
  EXPECT_EQ(tava(base + " --viewpoint 1,2").exit_code, 2);
  EXPECT_EQ(tava(base + " --viewpoint inspect=1,x,2").exit_code, 2);
  EXPECT_EQ(tava(base + " --viewpoint lift=3.4,1.2,1.4").exit_code, 2);
  EXPECT_EQ(tava(base + " --fault lost-telemetry@5").exit_code, 2);
  EXPECT_EQ(tava(base + " --fault gremlins@5:1").exit_code, 2);
  EXPECT_EQ(tava("assist --scenario " + scenario).exit_code, 2);
  // A recording that cannot be written is refused before anything flies: no report.
  const CommandResult unrecordable =
      tava(base + " --record " + (work_ / "no-such-folder" / "r.mcap").string() + " --out " +
           (work_ / "report.json").string());
  EXPECT_EQ(unrecordable.exit_code, 2);
  EXPECT_NE(unrecordable.err.find("r.mcap: cannot write"), std::string::npos) << unrecordable.err;
  EXPECT_FALSE(std::filesystem::exists(work_ / "report.json"));
  // No safe plan (exit 4): the viewpoint is beyond the tether's reach; the UAV stays home.
  const std::string short_tether = write("short.yaml", assist_room(1.5)).string();
  const CommandResult unreachable =
      tava("assist --scenario " + short_tether + " --task lift --viewpoint 3.4,1.2,1.4");
  EXPECT_EQ(unreachable.exit_code, 4) << unreachable.err;
  const nlohmann::json json = nlohmann::json::parse(unreachable.out);
  EXPECT_EQ(json["outcome"], "partial");
  EXPECT_FALSE(json["legs"][0]["planned"].get<bool>());
  EXPECT_TRUE(json["landed"].get<bool>());
}

}  // namespace
