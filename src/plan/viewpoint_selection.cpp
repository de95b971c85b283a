#include "tava/plan/viewpoint_selection.hpp"

#include <algorithm>

namespace tava {

std::vector<ViewpointChoice> select_viewpoints(const RiskField& field,
                                               const std::vector<ViewpointCandidate>& candidates,
                                               const ScalarField& reward,
                                               const SelectionConfig& config) {
  struct Scored {
    std::size_t candidate;
    double reward;
    double risk;
    double utility;
  };
  std::vector<Scored> scored;
  const bool collected = config.discount >= 0.0;
  for (std::size_t n = 0; n < candidates.size(); ++n) {
    const std::optional<double> risk = field.risk_at(candidates[n].voxel);
    if (!risk) continue;
    double value = candidates[n].reward;
    if (collected) {
      // Only here is the path needed before ranking; it is rebuilt for the winners below.
      value = 0.0;
      for (const FieldState& state : field.path_to(candidates[n].voxel)) {
        value = config.discount * value + reward.at(state.voxel);
      }
    }
    scored.push_back({n, value, *risk, value / std::max(*risk, config.min_risk)});
  }
  std::stable_sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) {
    if (a.utility != b.utility) return a.utility > b.utility;
    return a.risk < b.risk;
  });
  std::vector<ViewpointChoice> choices;
  for (std::size_t n = 0; n < std::min(scored.size(), config.alternatives + 1); ++n) {
    const Scored& best = scored[n];
    choices.push_back({candidates[best.candidate], best.reward, best.risk, best.utility,
                       field.path_to(candidates[best.candidate].voxel)});
  }
  return choices;
}

}  // namespace tava
