#include "tava/session/scenario_planner.hpp"

#include <gtest/gtest.h>

#include <string>

#include "session/session_test_support.hpp"

#include "tava/core/error.hpp"

namespace tava {
namespace {

using test_support::indoor_setup;

TEST(ScenarioPlanner, PlansFromTheGivenStartToAManualViewpointAndKeepsThePlan) {
  const Vec3 viewpoint(3.35, 1.95, 1.05);  // the paper's pass-gap view
  ScenarioPlanner planner(indoor_setup(), {{"pass-gap", viewpoint}});
  const Vec3 start = indoor_setup().default_start();
  const MissionRoute route = planner.plan_to("pass-gap", start, kPlanToTheEnd);
  ASSERT_FALSE(route.waypoints.empty());
  // The route runs from the start's voxel to the voxel of the viewpoint asked for.
  const double resolution = indoor_setup().loaded().map.geometry().resolution;
  EXPECT_LT((route.waypoints.front().position - start).cwiseAbs().maxCoeff(),
            0.5 * resolution + 1e-9);
  EXPECT_LT((route.viewpoint - viewpoint).cwiseAbs().maxCoeff(), 0.5 * resolution + 1e-9);
  EXPECT_LT((route.waypoints.back().position - route.viewpoint).norm(), 1e-9);
  EXPECT_GT(route.risk, 0.0);
  EXPECT_LT(route.risk, 1.0);
  ASSERT_EQ(planner.plans().size(), 1U);
  EXPECT_EQ(planner.plans()[0]["task"]["name"], "pass-gap");
  EXPECT_DOUBLE_EQ(planner.plans()[0]["risk"].get<double>(), route.risk);
}

TEST(ScenarioPlanner, RefusesBadManualViewpointsBeforeAnythingFlies) {
  EXPECT_THROW(ScenarioPlanner(indoor_setup(), {{"no-such-task", Vec3(3.0, 2.0, 1.0)}}),
               InputError);
  EXPECT_THROW(ScenarioPlanner(indoor_setup(), {{"pass-gap", Vec3(-50.0, 2.0, 1.0)}}), InputError);
  try {
    ScenarioPlanner planner(indoor_setup(), {{"pass-gap", Vec3(3.0, 2.0, -0.05)}});
    FAIL() << "a viewpoint below the floor was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("the viewpoint for 'pass-gap'"), std::string::npos)
        << error.what();
  }
}

TEST(ScenarioPlanner, AnUnknownTaskIsBadInput) {
  ScenarioPlanner planner(indoor_setup());
  EXPECT_THROW(planner.plan_to("no-such-task", indoor_setup().default_start(), kPlanToTheEnd),
               InputError);
  EXPECT_TRUE(planner.plans().empty());
}

TEST(ScenarioPlanner, AStoppedPlanEndsAtOnceWithoutARoute) {
  ScenarioPlanner planner(indoor_setup());
  const std::atomic<bool> stop{true};
  try {
    planner.plan_to("grasp-sensor", indoor_setup().default_start(), stop);
    FAIL() << "a stopped plan gave a route";
  } catch (const InfeasibleError& error) {
    EXPECT_NE(std::string(error.what()).find("planning stopped"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace tava
