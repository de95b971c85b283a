// `tava risk eval`: the formal risk of a given path on a small room, and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.hpp"

namespace {

using tava::cli_test::contains;

using tava::cli_test::CliTest;
using tava::cli_test::CommandResult;
using tava::cli_test::read_file;

// A room with a pillar the tether may wrap and a crate it may not; 0.2 m voxels, so the
// fields take milliseconds.
const std::string kRoom = tava::cli_test::pillar_room(
    "risk-room",
    "    - {name: crate, box: {center: [1.4, 2.1, 0.3], size: [0.4, 0.4, 0.6]},\n"
    "       tether_contact: false}\n",
    "");

// Around the pillar's -y side to behind it: the tether wraps the pillar.
const char* const kAroundThePillar =
    "# around the pillar\n"
    "0.6 1.5 1.0\n"
    "1.2 1.5 1.0\n"
    "1.4 0.6 1.0\n"
    "2.6 0.6 1.0\n"
    "3.2 1.5 1.0\n";

class RiskEvalTest : public CliTest {
 protected:
  std::string room() const { return write("room.yaml", kRoom).string(); }
  CommandResult eval(const std::string& path_text) const {
    return tava("risk eval --scenario " + room() + " --path " +
                write("path.txt", path_text).string());
  }
};

TEST_F(RiskEvalTest, APathsRiskIsEquation37OfItsStates) {
  const std::string out = (work_ / "risk.json").string();
  const CommandResult result = tava("risk eval --scenario " + room() + " --path " +
                                    write("path.txt", kAroundThePillar).string() + " --out " + out);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(result.out.empty());
  const nlohmann::json json = nlohmann::json::parse(read_file(out));
  for (const char* key : {"scenario", "path_file", "risk", "log_survival", "element_names",
                          "states", "contacts", "timings_ms"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["scenario"], "risk-room");
  EXPECT_EQ(json["feasible"], true);
  EXPECT_TRUE(json["failure"].is_null());
  const double risk = json["risk"].get<double>();
  EXPECT_GT(risk, 0.0);
  EXPECT_LT(risk, 1.0);
  EXPECT_NEAR(json["log_survival"].get<double>(), std::log1p(-risk), 1e-12);
  const nlohmann::json& names = json["element_names"];
  EXPECT_EQ(names.size(), 7U);
  ASSERT_EQ(json["states"].size(), 5U);
  double survival = 1.0;
  std::size_t index = 0;
  for (const nlohmann::json& state : json["states"]) {
    EXPECT_EQ(state["index"], index);
    EXPECT_EQ(state["line"], index + 2);  // after the comment line
    EXPECT_EQ(state["position"].size(), 3U);
    ASSERT_EQ(state["element_risk"].size(), names.size());
    double state_survival = 1.0;
    for (const nlohmann::json& name : names) {
      const double r = state["element_risk"][name.get<std::string>()].get<double>();
      EXPECT_GE(r, 0.0);
      EXPECT_LE(r, 1.0);
      state_survival *= 1.0 - r;
    }
    const double state_risk = state["state_risk"].get<double>();
    EXPECT_NEAR(state_risk, 1.0 - state_survival, 1e-12);
    survival *= 1.0 - state_risk;
    EXPECT_GT(state["clearance"].get<double>(), 0.0);
    EXPECT_GT(state["tether_length"].get<double>(), 0.0);
    ++index;
  }
  EXPECT_NEAR(risk, 1.0 - survival, 1e-12);
  // Behind the pillar the reel no longer sees the UAV: the tether wraps it, and the state
  // carries the contacts.
  EXPECT_GE(json["contacts"]["max_contacts"].get<int>(), 1);
  ASSERT_FALSE(json["contacts"]["events"].empty());
  EXPECT_EQ(json["contacts"]["events"][0]["object"], "pillar");
  EXPECT_EQ(json["states"][4]["contact_count"], json["contacts"]["max_contacts"]);
  EXPECT_GT(json["states"][4]["element_risk"]["contact_count"].get<double>(), 0.0);
  EXPECT_EQ(json["states"][0]["element_risk"]["contact_count"].get<double>(), 0.0);
}

TEST_F(RiskEvalTest, AShorterPrefixIsNoRiskier) {
  // Eq 3.7 multiplies survivals, so dropping the last waypoint cannot raise the risk.
  const CommandResult whole = eval(kAroundThePillar);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const CommandResult prefix = eval("0.6 1.5 1.0\n1.2 1.5 1.0\n1.4 0.6 1.0\n2.6 0.6 1.0\n");
  ASSERT_EQ(prefix.exit_code, 0) << prefix.err;
  EXPECT_LT(nlohmann::json::parse(prefix.out)["risk"].get<double>(),
            nlohmann::json::parse(whole.out)["risk"].get<double>());
}

// A path of one waypoint is one state: the UAV holds there. Its risk is that of the first state
// of any path from there (Eq 3.7 on a prefix of one).
TEST_F(RiskEvalTest, OneWaypointIsOneState) {
  const CommandResult whole = eval(kAroundThePillar);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const CommandResult single = eval("# hold\n0.6 1.5 1.0\n");
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const nlohmann::json json = nlohmann::json::parse(single.out);
  ASSERT_EQ(json["states"].size(), 1U);
  const nlohmann::json& state = json["states"][0];
  EXPECT_EQ(state["line"], 2);
  EXPECT_EQ(state["contact_count"], 0);
  EXPECT_GT(json["risk"].get<double>(), 0.0);
  EXPECT_EQ(json["risk"].get<double>(), state["state_risk"].get<double>());
  EXPECT_EQ(json["risk"].get<double>(),
            nlohmann::json::parse(whole.out)["states"][0]["state_risk"].get<double>());
  EXPECT_TRUE(json["contacts"]["events"].empty());
}

TEST_F(RiskEvalTest, APathThroughAnObstacleIsRefused) {
  const CommandResult result = eval("0.6 1.5 1.0\n1.2 1.5 1.0\n2.8 1.5 1.0\n");
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_TRUE(contains(result.err, "path.txt:3")) << result.err;
  EXPECT_TRUE(contains(result.err, "'pillar'")) << result.err;
  EXPECT_TRUE(result.out.empty());
}

TEST_F(RiskEvalTest, ATetherOnAForbiddenObjectIsInfeasible) {
  // Low behind the crate: the tether from the reel would wrap it.
  const CommandResult result = eval("0.6 1.5 1.0\n0.6 2.7 0.3\n2.2 2.7 0.3\n");
  EXPECT_EQ(result.exit_code, 4) << result.err;
  EXPECT_TRUE(contains(result.err, "'crate'")) << result.err;
  EXPECT_TRUE(contains(result.err, "path.txt:3: waypoint 2:")) << result.err;
  // The report is still written: no risk, the states before the failing waypoint, where and
  // why it failed.
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["feasible"], false);
  EXPECT_TRUE(json["risk"].is_null());
  EXPECT_TRUE(json["log_survival"].is_null());
  const nlohmann::json& failure = json["failure"];
  EXPECT_EQ(failure["waypoint"], 2);
  EXPECT_EQ(failure["line"], 3);
  const std::string message = failure["message"].get<std::string>();
  EXPECT_TRUE(contains(message, "'crate'")) << message;
  EXPECT_TRUE(contains(result.err, message)) << result.err;
  ASSERT_EQ(json["states"].size(), 2U);
  for (const nlohmann::json& state : json["states"]) {
    EXPECT_GE(state["state_risk"].get<double>(), 0.0);
    EXPECT_EQ(state["contact_count"], 0);
  }
  EXPECT_TRUE(json["contacts"]["events"].empty());
}

TEST_F(RiskEvalTest, BadFilesGiveTheLineAndExitCode3) {
  CommandResult result = eval("0.6 1.5 1.0\n1.2 one 1.0\n");
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_TRUE(contains(result.err, "path.txt:2")) << result.err;
  result = eval("# nothing to fly\n");
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_TRUE(contains(result.err, "path.txt: no waypoints")) << result.err;
  result = tava("risk eval --scenario " + (work_ / "missing.yaml").string() + " --path " +
                write("path.txt", kAroundThePillar).string());
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_TRUE(contains(result.err, "missing.yaml")) << result.err;
  EXPECT_EQ(tava("risk eval --scenario " + room()).exit_code, 2);
  EXPECT_EQ(tava("risk").exit_code, 2);
}

}  // namespace
