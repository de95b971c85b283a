// Open flight under the two risk profiles, planned in an empty 40 m aisle (a floor and two
// walls 4.4 m apart, nothing else): the field profile, the default, reads 10 m of open flight as
// at most 0.05 and reaches a viewpoint 34 m away; the paper profile keeps the figures of its
// per-state magnitudes (about 0.4 at 2.8 m, 0.9 at 9 m) and its risk cap stops the plan at 34 m.
// Also the two ways a plan can fail for want of reach: the cap, or the tether.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "tava/core/error.hpp"
#include "tava/map/distance_field.hpp"
#include "tava/map/inflation.hpp"
#include "tava/map/visibility_field.hpp"
#include "tava/plan/risk_costs.hpp"
#include "tava/plan/task_planner.hpp"
#include "tava/risk/risk_element.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava {
namespace {

// The hover point, 1 m above the reel, lies 1.5 m above the floor and 2.1 m from the nearer
// wall, so a flight along +x at its height keeps more than 1 m of clearance on either grid.
std::string aisle_scenario(double resolution, const std::string& risk) {
  return "name: aisle\n"
         "map:\n"
         "  bounds: {min: [0.0, 0.0, -0.4], max: [42.0, 5.2, 4.4]}\n"
         "  resolution: " +
         std::to_string(resolution) +
         "\n"
         "  visibility: {rays: 32, max_range: 10.0}\n"
         "  objects:\n"
         "    - {name: floor, ground: {height: 0.0}}\n"
         "    - {name: wall-right, box: {center: [21.0, 0.2, 1.5], size: [42.0, 0.4, 3.0]}}\n"
         "    - {name: wall-left, box: {center: [21.0, 5.0, 1.5], size: [42.0, 0.4, 3.0]}}\n"
         "ugv: {position: [1.5, 2.5, 0.0], reel_offset: [0.0, 0.0, 0.5]}\n"
         "uav: {radius: 0.3, max_tether_length: 40.0, hover_height: 1.0}\n"
         "tasks:\n"
         "  - {name: far-end, affordance: reachability, point: [40.0, 2.5, 0.2]}\n" +
         risk;
}

class Aisle {
 public:
  Aisle(double resolution, const std::string& risk)
      : scenario_(parse_scenario(aisle_scenario(resolution, risk), "aisle.yaml")),
        map_(build_map(scenario_)),
        distance_(compute_distance_field(map_)),
        visibility_(compute_visibility_field(map_, scenario_.map.visibility)),
        free_(inflate_obstacles(map_, distance_, scenario_.uav.radius)),
        model_(scenario_.risk) {}

  Vec3 start() const {
    return scenario_.ugv.reel_position() + Vec3(0.0, 0.0, scenario_.uav.hover_height);
  }
  const RiskModel& model() const { return model_; }
  RiskState locale_at(const Index3& voxel) const {
    return locale_risk_state(distance_, visibility_, scenario_.uav.radius, voxel);
  }

  // The plan from the hover point to the one viewpoint `metres` down the aisle at its height;
  // `max_tether_length` replaces the scenario's when given.
  TaskPlan plan_to(double metres, std::optional<double> max_tether_length = std::nullopt) const {
    const PlanningWorld world{map_,
                              free_,
                              distance_,
                              visibility_,
                              scenario_.ugv.reel_position(),
                              scenario_.uav.radius,
                              max_tether_length.value_or(scenario_.uav.max_tether_length),
                              model_.exposure_for_step(distance_.geometry.resolution)};
    const GridGeometry& geometry = map_.geometry();
    ViewpointCandidate candidate;
    candidate.voxel = *geometry.voxel_containing(start() + Vec3(metres, 0.0, 0.0));
    candidate.position = geometry.center(candidate.voxel);
    candidate.reward = 1.0;
    candidate.viewpoint_id = "down-the-aisle";
    const ScalarField reward{geometry, std::vector<float>(geometry.voxel_count(), 1.0F)};
    return plan_task(world, model_, start(), {candidate}, reward);
  }

 private:
  Scenario scenario_;
  VoxelMap map_;
  ScalarField distance_;
  ScalarField visibility_;
  InflatedMask free_;
  RiskModel model_;
};

double path_length(const TaskPlan& plan) {
  double length = 0.0;
  for (std::size_t n = 1; n < plan.best.path.size(); ++n) {
    length += (plan.best.path[n].position - plan.best.path[n - 1].position).norm();
  }
  return length;
}

// The flight is open: every state at least 1 m clear and seeing at least 3 m, no contact. The
// path may leave the straight line a little (below the hover point the tether is shorter, and
// the singularity above the reel is left soonest diagonally), never by much.
void expect_open_flight(const Aisle& aisle, const TaskPlan& plan, double metres) {
  const double length = path_length(plan);
  EXPECT_GE(length, metres - 1e-9);
  EXPECT_LE(length, 1.15 * metres);
  for (const FieldState& state : plan.best.path) {
    const RiskState quantities = aisle.locale_at(state.voxel);
    // The distance field is float: 1 m may read a few ulps less.
    EXPECT_GE(quantities.clearance, 1.0 - 1e-6) << state.position.transpose();
    EXPECT_GE(quantities.visibility, 3.0) << state.position.transpose();
  }
  EXPECT_EQ(plan.contacts.max_contact_count, 0U);
  EXPECT_NEAR(plan.breakdown.risk, plan.best.risk, 1e-9);
}

::testing::AssertionResult fails_with(const Aisle& aisle, double metres,
                                      std::optional<double> max_tether_length,
                                      const std::vector<std::string>& fragments) {
  try {
    aisle.plan_to(metres, max_tether_length);
  } catch (const InfeasibleError& error) {
    const std::string message = error.what();
    for (const std::string& fragment : fragments) {
      if (message.find(fragment) == std::string::npos) {
        return ::testing::AssertionFailure() << "'" << fragment << "' is not in: " << message;
      }
    }
    return ::testing::AssertionSuccess() << message;
  }
  return ::testing::AssertionFailure() << "the plan succeeded";
}

TEST(OpenFlight, TheFieldProfileReadsOpenFlightAsSmallAndReachesFar) {
  const Aisle aisle(0.2, "");  // no risk section: the default, the field profile
  EXPECT_EQ(aisle.model().max_risk(), risk_profile(RiskProfile::kField).max_risk);
  double last = 0.0;
  for (const double metres : {2.8, 9.0, 10.0, 19.0, 34.0}) {
    const TaskPlan plan = aisle.plan_to(metres);
    SCOPED_TRACE(metres);
    expect_open_flight(aisle, plan, metres);
    EXPECT_GT(plan.breakdown.risk, last);  // longer is riskier, only not absurdly so
    last = plan.breakdown.risk;
    if (metres == 10.0) {
      EXPECT_LE(plan.breakdown.risk, 0.05);
    }
    std::printf("field profile, viewpoint %.1f m away: risk %.4f, path %.2f m\n", metres,
                plan.breakdown.risk, path_length(plan));
  }
  EXPECT_LT(last, 0.5 * aisle.model().max_risk());  // 34 m is far from the cap
}

TEST(OpenFlight, ThePaperProfileKeepsItsFigures) {
  const Aisle aisle(0.2, "risk: {profile: paper}\n");
  EXPECT_EQ(aisle.model().calibration_step(), 0.4);
  const TaskPlan short_flight = aisle.plan_to(2.8);
  expect_open_flight(aisle, short_flight, 2.8);
  EXPECT_NEAR(short_flight.breakdown.risk, 0.40, 0.05);
  const TaskPlan longer_flight = aisle.plan_to(9.0);
  expect_open_flight(aisle, longer_flight, 9.0);
  EXPECT_NEAR(longer_flight.breakdown.risk, 0.91, 0.05);
  const TaskPlan long_flight = aisle.plan_to(19.0);
  expect_open_flight(aisle, long_flight, 19.0);
  EXPECT_GT(long_flight.breakdown.risk, 0.99);
  EXPECT_LT(long_flight.breakdown.risk, 0.999);
  for (const TaskPlan* plan : {&short_flight, &longer_flight, &long_flight}) {
    std::printf("paper profile, viewpoint %.1f m away: risk %.4f, path %.2f m\n",
                (plan->best.candidate.position - aisle.start()).norm(), plan->breakdown.risk,
                path_length(*plan));
  }
  // 34 m needs no more than the reel's 40 m of tether: the cap alone stops it.
  EXPECT_TRUE(fails_with(aisle, 34.0, std::nullopt,
                         {"the risk cap max_risk=0.999 limits the plan", "none of the 1 viewpoint",
                          "steps whose path risk would exceed the cap"}));
}

TEST(OpenFlight, PerMetreCalibrationKeepsTheRiskOfAFlightAcrossResolutions) {
  // The same 10 m on a grid twice as coarse: each state stands for twice the flight.
  const Aisle fine(0.2, "");
  const Aisle coarse(0.4, "");
  const double fine_risk = fine.plan_to(10.0).breakdown.risk;
  const double coarse_risk = coarse.plan_to(10.0).breakdown.risk;
  EXPECT_NEAR(coarse_risk, fine_risk, 0.1 * fine_risk);
}

TEST(OpenFlight, AFailedPlanSaysWhetherTheCapOrTheTetherStoppedIt) {
  // A scenario's own cap, over the field profile: 34 m of open flight reads more than 0.05.
  const Aisle capped(0.4, "risk: {max_risk: 0.05}\n");
  EXPECT_EQ(capped.model().max_risk(), 0.05);
  EXPECT_TRUE(fails_with(
      capped, 34.0, std::nullopt,
      {"the risk cap max_risk=0.05 limits the plan", "none of the 1 viewpoint", "refused"}));
  // 20 m of tether cannot reach 34 m, and the field profile's cap is far away: the tether's.
  const Aisle field(0.4, "");
  EXPECT_TRUE(fails_with(field, 34.0, 20.0,
                         {"none of the 1 viewpoint", "within the tether's 20.0 m",
                          "the risk cap max_risk=0.5 refused no step"}));
  EXPECT_FALSE(fails_with(field, 34.0, 20.0, {"limits the plan"}));
}

}  // namespace
}  // namespace tava
