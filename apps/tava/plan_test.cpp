// `tava plan`: its path written as a path file (--path-out) and valued back by `tava risk
// eval`, the reward of a manual viewpoint, and the output file errors.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_test_support.hpp"
#include "tava/core/types.hpp"
#include "tava/io/path_file.hpp"

namespace {

using tava::cli_test::contains;
using tava::cli_test::kIndoor;

using tava::cli_test::CliTest;
using tava::cli_test::CommandResult;
using tava::cli_test::read_file;

std::vector<tava::Vec3> positions_of(const nlohmann::json& plan) {
  std::vector<tava::Vec3> positions;
  for (const nlohmann::json& state : plan["path"]) {
    positions.emplace_back(state["position"][0].get<double>(), state["position"][1].get<double>(),
                           state["position"][2].get<double>());
  }
  return positions;
}

class PlanTest : public CliTest {
 protected:
  // `tava plan ARGUMENTS --path-out path.txt` on the indoor mock-up; the plan's JSON.
  nlohmann::json plan_with_path(const std::string& arguments) {
    const CommandResult result =
        tava("plan --scenario " + kIndoor + " " + arguments + " --path-out " + path_file());
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return nlohmann::json::parse(result.out);
  }
  std::string path_file() const { return (work_ / "path.txt").string(); }

  // The path file holds the plan's waypoints exactly, and `tava risk eval` values them as the
  // plan does. The tolerance is for the evaluation's own rounding only: risk eval and the
  // plan's breakdown evaluate the same formula on the same states.
  void expect_evaluated_as_planned(const nlohmann::json& plan) {
    const tava::PathFile path = tava::read_path(path_file());
    EXPECT_EQ(path.waypoints, positions_of(plan));
    const std::string text = read_file(path_file());
    EXPECT_TRUE(contains(text, "# tava plan: scenario 'indoor-mockup', task 'pass-gap'")) << text;
    const CommandResult evaluated =
        tava("risk eval --scenario " + kIndoor + " --path " + path_file());
    ASSERT_EQ(evaluated.exit_code, 0) << evaluated.err;
    const nlohmann::json risk = nlohmann::json::parse(evaluated.out);
    EXPECT_NEAR(risk["risk"].get<double>(), plan["risk"].get<double>(), 1e-9);
    ASSERT_EQ(risk["states"].size(), plan["path"].size());
  }
};

// By utility the pass-gap view is where the UAV already is: a plan of one state, which the
// path file and risk eval take as it is.
TEST_F(PlanTest, ThePathOutOfAPlanByUtilityIsValuedAsThePlan) {
  const nlohmann::json plan = plan_with_path("--task pass-gap");
  EXPECT_EQ(plan["path"].size(), 1U);
  expect_evaluated_as_planned(plan);
}

TEST_F(PlanTest, ThePathOutOfAManualPlanIsValuedAsThePlan) {
  const nlohmann::json plan = plan_with_path("--task pass-gap --viewpoint 3.35,1.95,1.05");
  EXPECT_EQ(plan["viewpoint"]["viewpoint"], "manual");
  EXPECT_GT(plan["path"].size(), 1U);
  expect_evaluated_as_planned(plan);
}

// The manual plan of the utility plan's own viewpoint rewards it as the utility plan does, to
// the last bit (the quality map's float field would round it).
TEST_F(PlanTest, AManualViewpointHasTheRewardOfItsVoxel) {
  for (const std::string task : {"pass-gap", "grasp-sensor"}) {
    SCOPED_TRACE(task);
    const CommandResult by_utility = tava("plan --scenario " + kIndoor + " --task " + task);
    ASSERT_EQ(by_utility.exit_code, 0) << by_utility.err;
    const nlohmann::json best = nlohmann::json::parse(by_utility.out);
    const nlohmann::json& position = best["viewpoint"]["position"];
    const CommandResult manual =
        tava("plan --scenario " + kIndoor + " --task " + task + " --viewpoint " +
             nlohmann::json(position[0]).dump() + "," + nlohmann::json(position[1]).dump() + "," +
             nlohmann::json(position[2]).dump());
    ASSERT_EQ(manual.exit_code, 0) << manual.err;
    const nlohmann::json fixed = nlohmann::json::parse(manual.out);
    EXPECT_EQ(fixed["viewpoint"]["position"], position);
    EXPECT_EQ(fixed["reward"].get<double>(), best["reward"].get<double>());
    EXPECT_EQ(fixed["viewpoint"]["reward"].get<double>(),
              best["viewpoint"]["reward"].get<double>());
  }
}

// By budget: the most rewarding view whose risk is within it, which the Pareto front shows; a
// budget nothing meets is "no feasible answer".
TEST_F(PlanTest, ByBudgetTheMostRewardingViewWithinItAsTheParetoFrontShows) {
  CommandResult result = tava("plan --scenario " + kIndoor + " --task pass-gap --pareto");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json by_utility = nlohmann::json::parse(result.out);
  EXPECT_EQ(by_utility["rule"], "utility");
  const nlohmann::json& front = by_utility["pareto_front"];
  ASSERT_GE(front.size(), 2U);
  for (std::size_t n = 1; n < front.size(); ++n) {
    EXPECT_GT(front[n]["risk"].get<double>(), front[n - 1]["risk"].get<double>());
    EXPECT_GT(front[n]["reward"].get<double>(), front[n - 1]["reward"].get<double>());
    EXPECT_GT(front[n]["path_length_m"].get<double>(), 0.0);
  }
  // The choice by utility is on the front.
  bool on_front = false;
  for (const nlohmann::json& point : front) {
    on_front = on_front || point["position"] == by_utility["viewpoint"]["position"];
  }
  EXPECT_TRUE(on_front);

  const double budget =
      0.5 * (front[front.size() - 2]["risk"].get<double>() + front.back()["risk"].get<double>());
  result = tava("plan --scenario " + kIndoor + " --task pass-gap --rule budget --risk-budget " +
                std::to_string(budget));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json by_budget = nlohmann::json::parse(result.out);
  EXPECT_EQ(by_budget["rule"], "budget");
  EXPECT_NEAR(by_budget["risk_budget"].get<double>(), budget, 1e-6);
  EXPECT_EQ(by_budget["viewpoint"]["reward"], front[front.size() - 2]["reward"]);
  EXPECT_LE(by_budget["viewpoint"]["risk"].get<double>(), budget);
  EXPECT_TRUE(by_budget["pareto_front"].empty());  // not asked for

  result =
      tava("plan --scenario " + kIndoor + " --task pass-gap --rule budget --risk-budget 0.001");
  EXPECT_EQ(result.exit_code, 4) << result.err;
  EXPECT_TRUE(contains(result.err, "within the risk budget 0.001")) << result.err;
}

TEST_F(PlanTest, OutputFilesThatCannotBeWrittenExitTwo) {
  const std::string nowhere = (work_ / "no-such-folder" / "out").string();
  CommandResult result =
      tava("plan --scenario " + kIndoor + " --task pass-gap --path-out " + nowhere + ".txt");
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_TRUE(contains(result.err, nowhere + ".txt: cannot write")) << result.err;
  EXPECT_TRUE(result.out.empty()) << "no plan without its path file";
  result = tava("plan --scenario " + kIndoor + " --task pass-gap --out " + nowhere + ".json");
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_TRUE(contains(result.err, nowhere + ".json: cannot write")) << result.err;
}

}  // namespace
