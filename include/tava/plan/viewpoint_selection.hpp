// Choosing where to fly: over the viewpoint candidates, the best utility = reward / risk of
// the minimum-risk path there ([Xiao2020tava: the staircase demonstration]), or the highest
// reward within a risk budget the operator sets; and the candidates' reward-risk Pareto front,
// so that the operator can see the trade-off.
#pragma once

#include <cstddef>
#include <vector>

#include "tava/map/scalar_field.hpp"
#include "tava/plan/risk_search.hpp"
#include "tava/viewpoint/quality_map.hpp"

namespace tava {

// How the viewpoint is chosen.
enum class ViewpointRule {
  kUtility,  // the paper's: the best reward / risk
  kBudget,   // the highest reward whose path risk is at most risk_budget (ties: lower risk)
};
const char* to_string(ViewpointRule rule);

struct SelectionConfig {
  ViewpointRule rule = ViewpointRule::kUtility;
  double risk_budget = 0.3;  // kBudget: the most path risk accepted
  // Also find the exact reward-risk Pareto front: the search then goes on until the
  // candidates of the highest reward are settled.
  bool pareto_front = false;
  std::size_t alternatives = 4;  // runners-up reported beside the best
  // Reward: at the destination only (the paper's demonstration) when negative; otherwise
  // collected along the path, reward <- discount * reward + reward(state) (arXiv 1903.03187).
  double discount = -1.0;
  double min_risk = 1e-6;  // risks below this count as this, so a utility stays finite
};

struct ViewpointChoice {
  ViewpointCandidate candidate;
  double reward = 0.0;   // at the destination, or collected along the path
  double risk = 0.0;     // of the minimum-risk path to the candidate
  double utility = 0.0;  // reward / max(risk, min_risk)
  std::vector<FieldState> path;
};

// The reachable candidates ranked by the rule, best first: by utility (ties: lower risk), or
// within the budget by reward (ties: lower risk); then the candidates' order. At most 1 +
// alternatives. `reward` is the quality map's field, used only when the reward is collected
// along the path. Empty when no candidate is reachable (within the budget).
std::vector<ViewpointChoice> select_viewpoints(const RiskField& field,
                                               const std::vector<ViewpointCandidate>& candidates,
                                               const ScalarField& reward,
                                               const SelectionConfig& config = {});

// The reachable candidates no other beats on both reward and risk (one of the two strictly),
// by increasing risk (and so increasing reward); of candidates equal on both, the first.
std::vector<ViewpointChoice> pareto_front(const RiskField& field,
                                          const std::vector<ViewpointCandidate>& candidates,
                                          const ScalarField& reward,
                                          const SelectionConfig& config = {});

}  // namespace tava
