// The search's step costs against the evaluator: on the indoor mock-up, the min-risk search's
// risk of a plan (the sum of its -log(1 - r) step costs) and Eq 3.7 evaluated on the planned
// path (risk_states_of, evaluate_path_risk) are the same number, up to rounding.
#include "tava/plan/risk_costs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "plan/scenario_world_test_support.hpp"
#include "tava/core/error.hpp"
#include "tava/core/random.hpp"
#include "tava/map/distance_field.hpp"
#include "tava/map/inflation.hpp"
#include "tava/map/tether_margin.hpp"
#include "tava/map/visibility_field.hpp"
#include "tava/plan/task_planner.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava {
namespace {

// The shipped scenario with its fields, as `tava plan` builds them.
struct IndoorWorld : test_support::ScenarioWorld {
  IndoorWorld() : ScenarioWorld("indoor-mockup") {}
};

// Both risks sum the same per-state, per-element terms -log(1 - r_k), each within a few ulps
// of the other (the search takes an action's geometry from the move, the evaluator from the
// voxel centres), in a different order: a few hundred terms of a path of some 50 states give
// an error of order 1e-14 in the log survival, and risk = 1 - exp(log survival) has a slope of
// at most 1. 1e-12 leaves room for longer paths.
constexpr double kRoundingTolerance = 1e-12;

// The search's tether label shares one anchor between the steps that find the same contact
// point, and contacts lie on a 0.1 mm lattice (find_grazing_contact): the planned path's own
// contacts are the search's anchors, to the bit.
struct Agreement {
  std::size_t max_contacts = 0;  // of the plan
  bool same_anchors = false;     // the search's anchors are the plan's, to rounding
  double risk_gap = 0.0;         // |risk - field risk|
};

// Plans to `voxel` as `tava plan --viewpoint` does; nothing when no plan reaches it. Checks the
// search's tether against the plan's, state by state, and the two risks against each other.
std::optional<Agreement> check_plan_to(const IndoorWorld& world, const Index3& voxel) {
  const GridGeometry& grid = world.map.geometry();
  const Vec3 start =
      world.scenario.ugv.reel_position() + Vec3(0.0, 0.0, world.scenario.uav.hover_height);
  const ScalarField no_reward{grid, std::vector<float>(grid.voxel_count(), 0.0F)};
  ViewpointCandidate candidate;
  candidate.voxel = voxel;
  candidate.position = grid.center(voxel);
  candidate.reward = 1.0;
  TaskPlan plan;
  try {
    plan = plan_task(world.planning(), world.model, start, {candidate}, no_reward);
  } catch (const InfeasibleError&) {
    return std::nullopt;  // a pocket the UAV cannot reach, or a tether the plan may not lay
  }
  const std::string label = "viewpoint voxel " + std::to_string(grid.index(voxel));
  const std::vector<FieldState>& searched = plan.best.path;
  EXPECT_EQ(searched.size(), plan.contacts.waypoints.size()) << label;
  double anchor_gap = 0.0;
  for (std::size_t n = 0; n < std::min(searched.size(), plan.contacts.waypoints.size()); ++n) {
    const PlannedWaypoint& planned = plan.contacts.waypoints[n];
    EXPECT_EQ(searched[n].tether.contacts, planned.contact_count()) << label << " state " << n;
    anchor_gap = std::max(anchor_gap, (searched[n].anchor - planned.active().point).norm());
  }
  const Agreement agreement{plan.contacts.max_contact_count, anchor_gap == 0.0,
                            std::abs(plan.breakdown.risk - plan.best.risk)};
  std::printf(
      "%s: %zu states, %zu contacts at most, anchors %.3g m apart, risk %.17g, "
      "off by %.3g\n",
      label.c_str(), searched.size(), plan.contacts.max_contact_count, anchor_gap,
      plan.breakdown.risk, agreement.risk_gap);
  EXPECT_TRUE(agreement.same_anchors) << label << ": anchors " << anchor_gap << " m apart";
  EXPECT_LE(agreement.risk_gap, kRoundingTolerance * std::max(1.0, plan.breakdown.risk)) << label;
  return agreement;
}

// The scenario's fields take seconds: computed once for the suite.
class RiskStepCostsOnIndoorMockup : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { world_ = std::make_unique<IndoorWorld>(); }
  static void TearDownTestSuite() { world_.reset(); }
  static std::unique_ptr<IndoorWorld> world_;
};
std::unique_ptr<IndoorWorld> RiskStepCostsOnIndoorMockup::world_;

TEST_F(RiskStepCostsOnIndoorMockup, TheSearchsRiskIsTheEvaluatorsOnManualViewpoints) {
  const IndoorWorld& world = *world_;
  const GridGeometry& grid = world.map.geometry();
  auto rng = make_rng(2024);
  std::uniform_int_distribution<std::size_t> pick(0, grid.voxel_count() - 1);
  int planned = 0;
  int contact_free = 0;
  int wrapped_alike = 0;  // plans with contacts whose anchors the search has exactly
  for (int tries = 0; tries < 400 && planned < 12; ++tries) {
    const std::size_t index = pick(rng);
    if (world.free.blocked[index] != 0) continue;
    const std::optional<Agreement> agreement = check_plan_to(world, grid.voxel_of_index(index));
    if (!agreement) continue;
    ++planned;
    contact_free += agreement->max_contacts == 0 ? 1 : 0;
    wrapped_alike += agreement->max_contacts > 0 && agreement->same_anchors ? 1 : 0;
  }
  EXPECT_EQ(planned, 12);
  // The sample holds both kinds, so the rounding tolerance is checked on wrapped tethers too.
  EXPECT_GE(contact_free, 4);
  EXPECT_GE(wrapped_alike, 1);
}

// The far corner of the room: the tether wraps late in a long path, where the search's anchor
// is one the label table interned from another step (with points rounded to 0.1 mm as keys and
// not on a lattice, such an anchor was up to 0.17 mm off the path's own contact, and the two
// risks 2.4e-8 apart).
TEST_F(RiskStepCostsOnIndoorMockup, AWrappedTetherFarFromTheReelKeepsTheRisk) {
  const IndoorWorld& world = *world_;
  const std::optional<Index3> voxel = world.map.geometry().voxel_containing(Vec3(7.45, 5.45, 2.85));
  ASSERT_TRUE(voxel.has_value());
  const std::optional<Agreement> agreement = check_plan_to(world, *voxel);
  ASSERT_TRUE(agreement.has_value());
  EXPECT_GE(agreement->max_contacts, 1U);
}

}  // namespace
}  // namespace tava
