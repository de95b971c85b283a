#include "early_stop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace tava::plan_detail {
namespace {

// A 4 x 1 x 1 grid: voxels 0..3 along x, voxel 3 blocked.
InflatedMask line_mask() {
  InflatedMask mask;
  mask.geometry = GridGeometry{Vec3::Zero(), 1.0, Index3(4, 1, 1)};
  mask.blocked = {0, 0, 0, 1};
  return mask;
}

ViewpointCandidate candidate_at(int x, double reward) {
  ViewpointCandidate candidate;
  candidate.voxel = Index3(x, 0, 0);
  candidate.reward = reward;
  return candidate;
}

// The search's cost for a risk: -log(1 - r).
double cost_of(double risk) { return -std::log1p(-risk); }

SelectionConfig best_only() {
  SelectionConfig selection;
  selection.alternatives = 0;
  return selection;
}

TEST(ViewpointEarlyStop, StopsOnceNoUnsettledCandidateCanWin) {
  const InflatedMask mask = line_mask();
  ViewpointEarlyStop stop(mask, {candidate_at(0, 1.0), candidate_at(1, 0.5)}, best_only());
  ASSERT_TRUE(stop.enabled());
  // The best settles first at risk 0.1 (utility 10); the other, reward 0.5, could reach at most
  // 0.5 / 0.1 = 5 from here on: the ranking is final.
  EXPECT_FALSE(stop.on_settled(0, cost_of(0.1)));
}

TEST(ViewpointEarlyStop, GoesOnWhileAnUnsettledCandidateCouldWin) {
  const InflatedMask mask = line_mask();
  ViewpointEarlyStop stop(mask, {candidate_at(0, 1.0), candidate_at(1, 0.5)}, best_only());
  // Reward 0.5 at risk 0.1: utility 5; reward 1.0 not settled could still reach 1.0 / 0.1.
  EXPECT_TRUE(stop.on_settled(1, cost_of(0.1)));
  // A voxel that is no candidate, settled at risk 0.15: 1.0 / 0.15 = 6.7 > 5, on.
  EXPECT_TRUE(stop.on_settled(2, cost_of(0.15)));
  // At risk 0.3 the bound 1.0 / 0.3 = 3.3 falls below 5.
  EXPECT_FALSE(stop.on_settled(2, cost_of(0.3)));
}

TEST(ViewpointEarlyStop, KeepsTheAlternativesRanked) {
  const InflatedMask mask = line_mask();
  SelectionConfig selection;
  selection.alternatives = 1;  // the best two
  ViewpointEarlyStop stop(mask, {candidate_at(0, 1.0), candidate_at(1, 0.9), candidate_at(2, 0.2)},
                          selection);
  // One settled: two are ranked, so the second place is still open.
  EXPECT_TRUE(stop.on_settled(0, cost_of(0.1)));
  // Both settled (utilities 10 and 4.5); reward 0.2 cannot beat 4.5 from risk 0.2 on (1.0).
  EXPECT_FALSE(stop.on_settled(1, cost_of(0.2)));
}

TEST(ViewpointEarlyStop, StopsWhenEveryReachableCandidateIsSettled) {
  const InflatedMask mask = line_mask();
  // The candidate in the blocked voxel, and one outside the grid, are never reachable.
  ViewpointEarlyStop stop(mask, {candidate_at(1, 0.5), candidate_at(3, 9.0), candidate_at(7, 9.0)},
                          best_only());
  EXPECT_FALSE(stop.on_settled(1, cost_of(0.4)));
}

TEST(ViewpointEarlyStop, NegativeRewardsAreBoundedByZero) {
  const InflatedMask mask = line_mask();
  ViewpointEarlyStop stop(mask, {candidate_at(0, 0.1), candidate_at(1, -2.0)}, best_only());
  // Utility 0.1 / 0.9 > 0 beats any negative reward, however small its risk.
  EXPECT_FALSE(stop.on_settled(0, cost_of(0.9)));
}

TEST(ViewpointEarlyStop, OffWhenTheRankingCouldDependOnUnsettledVoxels) {
  const InflatedMask mask = line_mask();
  SelectionConfig along_path = best_only();
  along_path.discount = 0.9;  // reward collected along the path
  ViewpointEarlyStop collected(mask, {candidate_at(0, 1.0), candidate_at(1, 0.5)}, along_path);
  EXPECT_FALSE(collected.enabled());
  EXPECT_TRUE(collected.on_settled(0, cost_of(0.1)));
  EXPECT_TRUE(collected.on_settled(1, cost_of(0.1)));

  ViewpointEarlyStop unknown(
      mask, {candidate_at(0, 1.0), candidate_at(1, std::numeric_limits<double>::quiet_NaN())},
      best_only());
  EXPECT_FALSE(unknown.enabled());
  EXPECT_TRUE(unknown.on_settled(0, cost_of(0.1)));

  // 0 / 0: a zero reward at a risk below the floor of zero is not ranked; the stop gives up.
  SelectionConfig no_floor = best_only();
  no_floor.min_risk = 0.0;
  ViewpointEarlyStop undefined(mask, {candidate_at(0, 0.0), candidate_at(1, 1.0)}, no_floor);
  EXPECT_TRUE(undefined.on_settled(0, 0.0));
  EXPECT_FALSE(undefined.enabled());
}

TEST(ViewpointEarlyStop, TheHookCallsTheStop) {
  const InflatedMask mask = line_mask();
  ViewpointEarlyStop stop(mask, {candidate_at(0, 1.0), candidate_at(1, 0.5)}, best_only());
  const auto hook = stop.hook();
  EXPECT_FALSE(hook(0, cost_of(0.1)));
}

}  // namespace
}  // namespace tava::plan_detail
