// `tava tether contacts`: the contact plans of the shipped iros-column paths, and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.hpp"

namespace {

using tava::cli_test::contains;
using tava::cli_test::kIndoor;
using tava::cli_test::kSource;

using tava::cli_test::CliTest;
using tava::cli_test::CommandResult;
using tava::cli_test::read_file;

const std::string kColumn = kSource + "/scenarios/iros-column.yaml";

std::string shipped_path(const std::string& name) {
  return kSource + "/scenarios/paths/iros-column/" + name + ".txt";
}

class TetherContactsTest : public CliTest {
 protected:
  nlohmann::json plan(const std::string& path_name) {
    const std::string out = (work_ / (path_name + ".json")).string();
    const CommandResult result = tava("tether contacts --scenario " + kColumn + " --path " +
                                      shipped_path(path_name) + " --out " + out);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    EXPECT_TRUE(result.out.empty());
    return nlohmann::json::parse(read_file(out));
  }
};

// The report's keys (docs/formats.md) and what each waypoint promises.
void expect_well_formed(const nlohmann::json& json) {
  for (const char* key :
       {"scenario", "reel", "waypoints", "events", "max_contacts", "timings_ms"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["scenario"], "iros-column");
  EXPECT_EQ(json["reel"], nlohmann::json::array({0.33, 1.65, 0.15}));
  std::size_t index = 0;
  for (const nlohmann::json& waypoint : json["waypoints"]) {
    EXPECT_EQ(waypoint["index"], index++);
    EXPECT_EQ(waypoint["position"].size(), 3U);
    EXPECT_NEAR(
        waypoint["total_length"].get<double>(),
        waypoint["static_length"].get<double>() + waypoint["effective_length"].get<double>(),
        1e-12);
    for (const nlohmann::json& contact : waypoint["contacts"]) {
      EXPECT_EQ(contact["object"], "cardboard-shaft");
      EXPECT_EQ(contact["point"].size(), 3U);
    }
    EXPECT_EQ(waypoint["contacts"].empty(), waypoint["static_length"].get<double>() == 0.0);
  }
  for (const char* timing :
       {"load_scenario", "build_map", "read_path", "check_path", "plan_contacts"}) {
    EXPECT_TRUE(json["timings_ms"].contains(timing)) << timing;
  }
  EXPECT_EQ(json["feasible"], true);
  EXPECT_TRUE(json["failure"].is_null());
}

TEST_F(TetherContactsTest, TheRayCastingPathKeepsTheTetherStraight) {
  const nlohmann::json json = plan("ray-casting");
  expect_well_formed(json);
  EXPECT_EQ(json["waypoint_count"], json["waypoints"].size());
  EXPECT_GT(json["waypoints"].size(), 100U);
  EXPECT_TRUE(json["events"].empty());
  EXPECT_EQ(json["max_contacts"], 0);
}

TEST_F(TetherContactsTest, TheRelaxationPathPushesAndThenPopsOneContact) {
  const nlohmann::json json = plan("one-contact-relax");
  expect_well_formed(json);
  ASSERT_EQ(json["events"].size(), 2U);
  const nlohmann::json& push = json["events"][0];
  const nlohmann::json& pop = json["events"][1];
  EXPECT_EQ(push["kind"], "push");
  EXPECT_EQ(push["depth"], 1);
  EXPECT_EQ(push["object"], "cardboard-shaft");
  EXPECT_EQ(pop["kind"], "pop");
  EXPECT_EQ(pop["depth"], 0);
  EXPECT_EQ(pop["point"], push["point"]);
  EXPECT_LT(push["waypoint"].get<int>(), pop["waypoint"].get<int>());
  EXPECT_EQ(json["max_contacts"], 1);
  // The line of a waypoint in the file: comment lines precede the first, then one a line.
  const std::string text = read_file(shipped_path("one-contact-relax"));
  int first_line = 1;
  for (std::size_t at = 0; text.compare(at, 1, "#") == 0; at = text.find('\n', at) + 1) {
    ++first_line;
  }
  EXPECT_EQ(json["waypoints"][0]["line"], first_line);
  EXPECT_EQ(push["line"], push["waypoint"].get<int>() + first_line);
  const nlohmann::json& wrapped = json["waypoints"][push["waypoint"].get<int>()];
  ASSERT_EQ(wrapped["contacts"].size(), 1U);
  EXPECT_EQ(wrapped["contacts"][0]["point"], push["point"]);
  EXPECT_TRUE(json["waypoints"][pop["waypoint"].get<int>()]["contacts"].empty());
}

TEST_F(TetherContactsTest, TheTwoContactPathWrapsTwoEdgesAndKeepsThem) {
  const nlohmann::json json = plan("two-contacts");
  expect_well_formed(json);
  ASSERT_EQ(json["events"].size(), 2U);
  EXPECT_EQ(json["events"][0]["kind"], "push");
  EXPECT_EQ(json["events"][1]["kind"], "push");
  EXPECT_EQ(json["events"][1]["depth"], 2);
  EXPECT_EQ(json["max_contacts"], 2);
  EXPECT_EQ(json["waypoints"].back()["contacts"].size(), 2U);
  // Both on the shaft's -y face (y = 1.485 less the offset), near then far edge.
  EXPECT_NEAR(json["events"][0]["point"][0].get<double>(), 1.483, 1e-3);
  EXPECT_NEAR(json["events"][1]["point"][0].get<double>(), 1.817, 1e-3);
  EXPECT_NEAR(json["events"][0]["point"][1].get<double>(), 1.483, 1e-3);
  EXPECT_NEAR(json["events"][1]["point"][1].get<double>(), 1.483, 1e-3);
}

TEST_F(TetherContactsTest, WritesToStdoutWithoutOut) {
  const CommandResult result =
      tava("tether contacts --scenario " + kColumn + " --path " + shipped_path("two-contacts"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(nlohmann::json::parse(result.out)["max_contacts"], 2);
  EXPECT_TRUE(contains(result.err, "2 formed")) << result.err;
}

// One waypoint: the UAV takes off to it and holds, on the reel's straight tether (the reel
// sees waypoint 0).
TEST_F(TetherContactsTest, OneWaypointHangsOnTheStraightTether) {
  const CommandResult result = tava("tether contacts --scenario " + kColumn + " --path " +
                                    write("hold.txt", "# hold here\n0.8 1.65 1.0\n").string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  expect_well_formed(json);
  EXPECT_EQ(json["waypoint_count"], 1);
  ASSERT_EQ(json["waypoints"].size(), 1U);
  const nlohmann::json& waypoint = json["waypoints"][0];
  EXPECT_EQ(waypoint["line"], 2);
  EXPECT_TRUE(waypoint["contacts"].empty());
  EXPECT_EQ(waypoint["static_length"].get<double>(), 0.0);
  // Reel (0.33, 1.65, 0.15) to the waypoint, straight.
  EXPECT_NEAR(waypoint["effective_length"].get<double>(), std::hypot(0.8 - 0.33, 1.0 - 0.15),
              1e-12);
  EXPECT_TRUE(json["events"].empty());
  EXPECT_EQ(json["max_contacts"], 0);
  EXPECT_EQ(json["longest_tether"]["waypoint"], 0);
}

TEST_F(TetherContactsTest, BadPathFilesExitWithThreeAndTheirLine) {
  const auto run = [&](const std::string& text) {
    const auto path = write("path.txt", text);
    return tava("tether contacts --scenario " + kColumn + " --path " + path.string());
  };
  const struct {
    const char* text;
    const char* message;
  } cases[] = {
      {"0.8 1.65 1.0\n1.0 0.8 abc\n", "path.txt:2: z: not a number: 'abc'"},
      {"", "path.txt: no waypoints"},
      {"# only a comment\n\n", "path.txt: no waypoints"},
      {"0.8 1.65 1.0\n1.0 0.8 1.1 0.01\n", "path.txt:2: a waypoint is three numbers"},
      // In the shaft, and too close to it.
      {"0.8 1.65 1.0\n1.65 1.65 1.0\n", "path.txt:2: waypoint (1.650, 1.650, 1.000) is within"},
      {"0.8 1.65 1.0\n1.3 1.65 1.0\n", "of 'cardboard-shaft'"},
      // Too close to the floor.
      {"0.8 1.65 1.0\n0.8 1.65 0.2\n",
       "path.txt:2: waypoint (0.800, 1.650, 0.200) is within "
       "the UAV's radius (0.5 m) of 'floor'"},
      // Outside the map.
      {"0.8 1.65 1.0\n3.5 1.65 1.0\n", "path.txt:2: waypoint (3.500, 1.650, 1.000) lies outside"},
      // Both ends clear, the flight between them through the shaft.
      {"# a\n1.0 1.0 1.0\n2.3 2.3 1.0\n",
       "path.txt:3: the straight flight from the previous "
       "waypoint (line 2)"},
      // The reel cannot see the first waypoint.
      {"2.85 1.65 1.0\n2.85 1.0 1.0\n", "path.txt:1: the reel (0.330, 1.650, 0.150) does not see"},
  };
  for (const auto& bad : cases) {
    const CommandResult result = run(bad.text);
    EXPECT_EQ(result.exit_code, 3) << bad.text << result.err;
    EXPECT_TRUE(contains(result.err, bad.message)) << bad.text << result.err;
    EXPECT_TRUE(result.out.empty());
  }
  const CommandResult missing =
      tava("tether contacts --scenario " + kColumn + " --path " + (work_ / "none.txt").string());
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_TRUE(contains(missing.err, "none.txt: cannot open")) << missing.err;
}

TEST_F(TetherContactsTest, AContactOnAnObjectThatForbidsItExitsWithFour) {
  // indoor-mockup: only the two cardboard columns may be touched. Flying low behind the
  // exercise ball wraps the tether around it.
  const auto path = write("ball.txt",
                          "# behind the exercise ball\n2.5 3.5 1.5\n1.2 5.0 1.0\n1.0 5.8 0.6\n"
                          "1.9 6.0 0.6\n");
  const std::string out = (work_ / "ball.json").string();
  const CommandResult result =
      tava("tether contacts --scenario " + kIndoor + " --path " + path.string() + " --out " + out);
  EXPECT_EQ(result.exit_code, 4) << result.err;
  EXPECT_TRUE(contains(result.err,
                       "ball.txt:5: waypoint 3: the tether would wrap "
                       "'exercise-ball'"))
      << result.err;
  EXPECT_TRUE(contains(result.err, "does not allow tether contact")) << result.err;
  // The report names the waypoint and holds the three before it.
  const nlohmann::json json = nlohmann::json::parse(read_file(out));
  EXPECT_EQ(json["feasible"], false);
  EXPECT_EQ(json["failure"]["waypoint"], 3);
  EXPECT_EQ(json["failure"]["line"], 5);
  EXPECT_TRUE(contains(json["failure"]["message"].get<std::string>(), "'exercise-ball'"));
  EXPECT_EQ(json["waypoints"].size(), 3U);
  EXPECT_EQ(json["waypoint_count"], 4);
}

TEST_F(TetherContactsTest, TooLittleTetherExitsWithFour) {
  const auto scenario = write("short.yaml", R"(name: short-tether
map:
  bounds: {min: [0, 0, 0], max: [4, 4, 3]}
  resolution: 0.1
ugv: {position: [0.5, 0.5, 0]}
uav: {radius: 0.3, max_tether_length: 2.0}
tasks:
  - {name: look, affordance: reachability, point: [1, 1, 0.5]}
)");
  const auto path = write("far.txt", "0.8 0.8 1.0\n3.0 3.0 1.5\n");
  const CommandResult short_tether =
      tava("tether contacts --scenario " + scenario.string() + " --path " + path.string());
  EXPECT_EQ(short_tether.exit_code, 4) << short_tether.err;
  EXPECT_TRUE(contains(short_tether.err, "far.txt:2: waypoint 1: the tether would need"))
      << short_tether.err;
  EXPECT_TRUE(contains(short_tether.err, "the reel holds 2.00 m")) << short_tether.err;
  // The report, on stdout without --out: waypoint 0 planned, waypoint 1 failed.
  const nlohmann::json json = nlohmann::json::parse(short_tether.out);
  EXPECT_EQ(json["failure"]["waypoint"], 1);
  EXPECT_EQ(json["failure"]["line"], 2);
  EXPECT_TRUE(contains(json["failure"]["message"].get<std::string>(), "the reel holds 2.00 m"));
  ASSERT_EQ(json["waypoints"].size(), 1U);
  EXPECT_TRUE(json["events"].empty());
}

// An infeasible path (exit 4) still writes its report: the waypoints planned before the one
// that failed, the events up to the failure, and where and why it failed.
TEST_F(TetherContactsTest, AnInfeasiblePathReportsWhatWasPlannedUpToTheFailure) {
  const nlohmann::json whole = plan("two-contacts");
  const std::string out = (work_ / "limited.json").string();
  const CommandResult result = tava("tether contacts --max-contacts 1 --scenario " + kColumn +
                                    " --path " + shipped_path("two-contacts") + " --out " + out);
  EXPECT_EQ(result.exit_code, 4) << result.err;
  const nlohmann::json json = nlohmann::json::parse(read_file(out));
  EXPECT_EQ(json["feasible"], false);
  EXPECT_EQ(json["contact_limit"], 1);
  // It fails where the unlimited plan wraps its second edge.
  const nlohmann::json& second_push = whole["events"][1];
  const nlohmann::json& failure = json["failure"];
  EXPECT_EQ(failure["waypoint"], second_push["waypoint"]);
  EXPECT_EQ(failure["line"], second_push["line"]);
  const std::string message = failure["message"].get<std::string>();
  EXPECT_TRUE(contains(message, "two-contacts.txt:" + std::to_string(failure["line"].get<int>()) +
                                    ": waypoint " + std::to_string(failure["waypoint"].get<int>()) +
                                    ": the tether would need more than 1 contacts"))
      << message;
  EXPECT_TRUE(contains(result.err, message)) << result.err;
  // Up to there, the unlimited plan.
  EXPECT_EQ(json["waypoint_count"], whole["waypoint_count"]);
  const std::size_t planned = failure["waypoint"].get<std::size_t>();
  ASSERT_EQ(json["waypoints"].size(), planned);
  for (std::size_t index = 0; index < planned; ++index) {
    EXPECT_EQ(json["waypoints"][index], whole["waypoints"][index]) << index;
  }
  ASSERT_EQ(json["events"].size(), 1U);
  EXPECT_EQ(json["events"][0], whole["events"][0]);
  EXPECT_EQ(json["max_contacts"], 1);
  EXPECT_LT(json["longest_tether"]["waypoint"].get<std::size_t>(), planned);
}

// README.md's own scene, a route round the column ending straight behind it on the line from
// the reel through the column: the tether wraps the column's two +y edges.
TEST_F(TetherContactsTest, TheReadmeSiteRouteEndingStraightBehindTheColumnWrapsTwoEdges) {
  const auto scenario = write("my-site.yaml", R"(name: my-site
map:
  bounds: {min: [0, 0, -0.1], max: [12, 8, 4]}
  resolution: 0.1
  objects:
    - {name: floor, ground: {height: 0.0}}
    - {name: column, box: {center: [6, 4, 1.5], size: [0.4, 0.4, 3.0]}, tether_contact: true}
ugv: {position: [1, 4, 0], yaw_deg: 0, reel_offset: [-0.2, 0, 0.45]}
uav: {radius: 0.5, body_radius: 0.2, max_tether_length: 12}
tasks:
  - {name: open-valve, affordance: manipulability, point: [7, 4, 0.8], heading_deg: 0}
)");
  const auto route =
      write("route.txt", "0.8 4.0 1.0\n5 4.8 2.4\n6 5.0 2.4\n7.2 4.8 2.4\n7.2 4.0 1.45\n");
  const CommandResult result =
      tava("tether contacts --scenario " + scenario.string() + " --path " + route.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["max_contacts"], 2);
  const nlohmann::json& contacts = json["waypoints"].back()["contacts"];
  ASSERT_EQ(contacts.size(), 2U);
  EXPECT_NEAR(contacts[0]["point"][0].get<double>(), 5.798, 1e-9);
  EXPECT_NEAR(contacts[1]["point"][0].get<double>(), 6.202, 1e-9);
  for (const nlohmann::json& contact : contacts) {
    EXPECT_NEAR(contact["point"][1].get<double>(), 4.202, 1e-9);
    EXPECT_EQ(contact["object"], "column");
  }
}

TEST_F(TetherContactsTest, UsageErrorsExitWithTwo) {
  EXPECT_EQ(tava("tether").exit_code, 2);
  EXPECT_EQ(tava("tether contacts --scenario " + kColumn).exit_code, 2);
  EXPECT_EQ(tava("tether contacts --path " + shipped_path("two-contacts")).exit_code, 2);
  EXPECT_EQ(tava("tether contacts --scenario " + kColumn + " --path " +
                 shipped_path("two-contacts") + " --max-contacts -1")
                .exit_code,
            2);
}

}  // namespace
