#include "early_stop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tava::plan_detail {

namespace {

// The bound lowers the settled risk by this fraction before dividing, so that an expm1 not
// exactly monotone in its last bit cannot make a candidate settled later look riskier than it is.
constexpr double kRiskRoundingMargin = 1e-12;

}  // namespace

ViewpointEarlyStop::ViewpointEarlyStop(const InflatedMask& free,
                                       const std::vector<ViewpointCandidate>& candidates,
                                       const SelectionConfig& selection)
    : risk_floor_(selection.min_risk),
      by_budget_(selection.rule == ViewpointRule::kBudget),
      budget_(selection.risk_budget),
      front_(selection.pareto_front),
      ranked_(selection.alternatives == std::numeric_limits<std::size_t>::max()
                  ? selection.alternatives
                  : selection.alternatives + 1),
      enabled_(selection.discount < 0.0) {
  const GridGeometry& geometry = free.geometry;
  is_candidate_.assign(geometry.voxel_count(), 0);
  settled_.assign(geometry.voxel_count(), 0);
  for (const ViewpointCandidate& candidate : candidates) {
    if (std::isnan(candidate.reward)) enabled_ = false;
    if (!geometry.contains(candidate.voxel)) continue;  // never reachable
    const std::size_t voxel = geometry.index(candidate.voxel);
    if (free.blocked[voxel] != 0) continue;  // never reachable
    is_candidate_[voxel] = 1;
    by_voxel_.emplace_back(voxel, candidate.reward);
    by_reward_.emplace_back(candidate.reward, voxel);
  }
  std::sort(by_voxel_.begin(), by_voxel_.end());
  std::sort(by_reward_.begin(), by_reward_.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
}

bool ViewpointEarlyStop::on_settled(std::size_t voxel, double cost) {
  if (!enabled_) return true;
  if (is_candidate_[voxel] != 0) {
    settled_[voxel] = 1;
    // The same expressions as RiskField::risk_at and select_viewpoints, so the same doubles.
    const double risk = -std::expm1(-cost);
    const auto [first, last] =
        std::equal_range(by_voxel_.begin(), by_voxel_.end(), std::make_pair(voxel, 0.0),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto entry = first; entry != last; ++entry) {
      const double utility = entry->second / std::max(risk, risk_floor_);
      if (std::isnan(utility)) {  // 0 / 0: the ranking is not defined; do not guess it
        enabled_ = false;
        return true;
      }
      if (best_.size() < ranked_) {
        best_.push(utility);
      } else if (utility > best_.top()) {
        best_.pop();
        best_.push(utility);
      }
    }
    while (next_unsettled_ < by_reward_.size() && settled_[by_reward_[next_unsettled_].second]) {
      ++next_unsettled_;
    }
  }
  if (next_unsettled_ == by_reward_.size()) return false;  // every reachable candidate is known
  const double largest_reward = by_reward_[next_unsettled_].first;
  // A candidate of the highest reward not settled: the front is not known yet.
  if (front_ && !(largest_reward < by_reward_.front().first)) return true;
  const double risk = -std::expm1(-cost) * (1.0 - kRiskRoundingMargin);
  if (by_budget_) return !(risk > budget_);
  if (best_.size() < ranked_) return true;
  // A negative reward has a negative utility whatever its risk: bound it by 0.
  const double bound = largest_reward >= 0.0 ? largest_reward / std::max(risk, risk_floor_) : 0.0;
  return !(bound < best_.top());
}

std::function<bool(std::size_t, double)> ViewpointEarlyStop::hook() {
  return [this](std::size_t voxel, double cost) { return on_settled(voxel, cost); };
}

}  // namespace tava::plan_detail
