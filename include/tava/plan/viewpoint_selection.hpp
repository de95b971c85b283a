// Choosing where to fly: over the viewpoint candidates, the best utility = reward / risk of
// the minimum-risk path there ([Xiao2020tava: the staircase demonstration]).
#pragma once

#include <cstddef>
#include <vector>

#include "tava/map/scalar_field.hpp"
#include "tava/plan/risk_search.hpp"
#include "tava/viewpoint/quality_map.hpp"

namespace tava {

struct SelectionConfig {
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

// The reachable candidates ranked by utility, best first (ties: lower risk, then the
// candidates' order): at most 1 + alternatives. `reward` is the quality map's field, used only
// when the reward is collected along the path. Empty when no candidate is reachable.
std::vector<ViewpointChoice> select_viewpoints(const RiskField& field,
                                               const std::vector<ViewpointCandidate>& candidates,
                                               const ScalarField& reward,
                                               const SelectionConfig& config = {});

}  // namespace tava
