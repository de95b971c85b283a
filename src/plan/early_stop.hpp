// Stopping the min-risk search once no viewpoint it has not settled can enter the ranking.
//
// The search settles voxels in non-decreasing risk, so a candidate not settled yet has risk at
// least r, the risk just settled: its utility is at most (the largest reward not settled) /
// max(r, min_risk). Once that bound is below the k-th best utility already settled (k = 1 +
// alternatives), the ranking select_viewpoints makes is final. By budget, the ranking is final
// once r exceeds the budget. For the Pareto front, the search goes on until every candidate of
// the highest reward is settled: any other candidate is then riskier than one of them and no
// more rewarding, so dominated. Valid only with the reward at the destination, and in the
// search's risk order (not toward one goal); with the reward collected along the path the
// search runs to the end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

#include "tava/map/inflation.hpp"
#include "tava/plan/viewpoint_selection.hpp"

namespace tava::plan_detail {

class ViewpointEarlyStop {
 public:
  // `free` is the search's free mask (candidates in blocked voxels are never reached).
  ViewpointEarlyStop(const InflatedMask& free, const std::vector<ViewpointCandidate>& candidates,
                     const SelectionConfig& selection);

  // False when the ranking may depend on voxels the search has not settled at any point (the
  // reward collected along the path, or a reward that is not a number).
  bool enabled() const { return enabled_; }

  // RiskSearchConfig::on_settled: voxel `voxel` settled at cost -log(1 - risk); false: stop.
  bool on_settled(std::size_t voxel, double cost);

  // A hook for RiskSearchConfig::on_settled that calls this one (which must outlive it).
  std::function<bool(std::size_t, double)> hook();

 private:
  double risk_floor_ = 0.0;  // SelectionConfig::min_risk
  bool by_budget_ = false;   // ViewpointRule::kBudget
  double budget_ = 0.0;      // SelectionConfig::risk_budget
  bool front_ = false;       // SelectionConfig::pareto_front
  std::size_t ranked_ = 1;   // 1 + alternatives: the choices select_viewpoints returns
  bool enabled_ = false;
  std::vector<std::uint8_t> is_candidate_;                 // per voxel
  std::vector<std::pair<std::size_t, double>> by_voxel_;   // (voxel, reward), sorted
  std::vector<std::pair<double, std::size_t>> by_reward_;  // (reward, voxel), largest first
  std::vector<std::uint8_t> settled_;                      // per voxel, candidates' only
  std::size_t next_unsettled_ = 0;  // by_reward_'s first entry whose voxel is not settled
  // The best `ranked_` utilities of settled candidates; its top is the worst of them.
  std::priority_queue<double, std::vector<double>, std::greater<>> best_;
};

}  // namespace tava::plan_detail
