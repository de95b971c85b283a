// `tava plan --baselines`: the shortest and the additive state-risk paths to the formal
// planner's viewpoint, valued by the same risk.
#include <gtest/gtest.h>

#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_test_support.hpp"

namespace {

using tava::cli_test::CliTest;
using tava::cli_test::CommandResult;

// A small room with one pillar and the shipped viewpoint study: the planner runs in
// milliseconds.
std::string baseline_room() {
  return tava::cli_test::pillar_room(
      "baseline-room", "",
      "  - {name: inspect, affordance: reachability, point: [3.2, 1.5, 0.3], heading_deg: 180}\n"
      "  - {name: behind, affordance: manipulability, point: [3.0, 1.5, 0.4], heading_deg: 0}\n");
}

// The formal planner minimizes Eq 3.7 to every voxel, and it is exact where the traverse terms
// are a function of the voxel alone (no tether contact: [Xiao2020risk: the planner, Algorithm 2]
// proves exactness for locale and action terms). In this room the formal plans to both tasks'
// viewpoints have no contact (checked below), so neither baseline can find a less risky path there.
TEST_F(CliTest, BaselinesAreNoSaferThanTheFormalPlan) {
  const std::string scenario = write("room.yaml", baseline_room()).string();
  for (const std::string task : {"inspect", "behind"}) {
    SCOPED_TRACE(task);
    const CommandResult result =
        tava("plan --scenario " + scenario + " --task " + task + " --baselines");
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const nlohmann::json json = nlohmann::json::parse(result.out);
    ASSERT_TRUE(json.contains("baselines"));
    const nlohmann::json& baselines = json["baselines"];
    for (const char* name : {"formal", "shortest", "additive_state_risk"}) {
      SCOPED_TRACE(name);
      ASSERT_TRUE(baselines.contains(name));
      for (const char* key :
           {"cost", "feasible", "reason", "risk", "length_m", "waypoints", "max_contacts"}) {
        EXPECT_TRUE(baselines[name].contains(key)) << key;
      }
      ASSERT_TRUE(baselines[name]["feasible"].get<bool>()) << baselines[name]["reason"];
      EXPECT_EQ(baselines[name]["reason"], "");
      EXPECT_GE(baselines[name]["waypoints"].get<int>(), 1);
    }
    const nlohmann::json& formal = baselines["formal"];
    EXPECT_EQ(formal["risk"].get<double>(), json["risk"].get<double>());
    EXPECT_EQ(formal["waypoints"], json["path"].size());
    ASSERT_EQ(formal["max_contacts"], 0);
    const double formal_risk = formal["risk"].get<double>();
    EXPECT_GE(baselines["shortest"]["risk"].get<double>(), formal_risk - 1e-12);
    EXPECT_GE(baselines["additive_state_risk"]["risk"].get<double>(), formal_risk - 1e-12);
    // The shortest path is the shortest.
    const double shortest_m = baselines["shortest"]["length_m"].get<double>();
    EXPECT_LE(shortest_m, formal["length_m"].get<double>() + 1e-9);
    EXPECT_LE(shortest_m, baselines["additive_state_risk"]["length_m"].get<double>() + 1e-9);
  }
  // Only on request.
  const CommandResult plain = tava("plan --scenario " + scenario + " --task inspect");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("baselines"));
}

// `tava risk eval` values a path as the planner values its own: on the planned path it gives
// the plan's risk and per-state breakdown.
TEST_F(CliTest, RiskEvalOfThePlannedPathIsThePlansRisk) {
  const std::string scenario = write("room.yaml", baseline_room()).string();
  const CommandResult planned = tava("plan --scenario " + scenario + " --task inspect");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  const nlohmann::json plan = nlohmann::json::parse(planned.out);
  std::ostringstream path;
  path << std::setprecision(17);
  for (const nlohmann::json& state : plan["path"]) {
    path << state["position"][0].get<double>() << ' ' << state["position"][1].get<double>() << ' '
         << state["position"][2].get<double>() << '\n';
  }
  const CommandResult evaluated = tava("risk eval --scenario " + scenario + " --path " +
                                       write("planned.txt", path.str()).string());
  ASSERT_EQ(evaluated.exit_code, 0) << evaluated.err;
  const nlohmann::json risk = nlohmann::json::parse(evaluated.out);
  EXPECT_NEAR(risk["risk"].get<double>(), plan["risk"].get<double>(), 1e-12);
  ASSERT_EQ(risk["states"].size(), plan["path"].size());
  for (std::size_t n = 0; n < plan["path"].size(); ++n) {
    EXPECT_NEAR(risk["states"][n]["state_risk"].get<double>(),
                plan["path"][n]["state_risk"].get<double>(), 1e-12)
        << n;
  }
}

}  // namespace
