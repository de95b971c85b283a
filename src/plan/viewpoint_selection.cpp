#include "tava/plan/viewpoint_selection.hpp"

#include <algorithm>

namespace tava {

const char* to_string(ViewpointRule rule) {
  switch (rule) {
    case ViewpointRule::kUtility:
      return "utility";
    case ViewpointRule::kBudget:
      return "budget";
  }
  return "unknown";
}

namespace {

struct Scored {
  std::size_t candidate;
  double reward;
  double risk;
  double utility;
};

// Every reachable candidate with its reward, risk and utility, in the candidates' order.
std::vector<Scored> score(const RiskField& field, const std::vector<ViewpointCandidate>& candidates,
                          const ScalarField& reward, const SelectionConfig& config) {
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
  return scored;
}

std::vector<ViewpointChoice> choices_of(const RiskField& field,
                                        const std::vector<ViewpointCandidate>& candidates,
                                        const std::vector<Scored>& scored, std::size_t count) {
  std::vector<ViewpointChoice> choices;
  for (std::size_t n = 0; n < std::min(scored.size(), count); ++n) {
    const Scored& chosen = scored[n];
    choices.push_back({candidates[chosen.candidate], chosen.reward, chosen.risk, chosen.utility,
                       field.path_to(candidates[chosen.candidate].voxel)});
  }
  return choices;
}

}  // namespace

std::vector<ViewpointChoice> select_viewpoints(const RiskField& field,
                                               const std::vector<ViewpointCandidate>& candidates,
                                               const ScalarField& reward,
                                               const SelectionConfig& config) {
  std::vector<Scored> scored = score(field, candidates, reward, config);
  if (config.rule == ViewpointRule::kBudget) {
    std::erase_if(scored, [&config](const Scored& s) { return !(s.risk <= config.risk_budget); });
    std::stable_sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) {
      if (a.reward != b.reward) return a.reward > b.reward;
      return a.risk < b.risk;
    });
  } else {
    std::stable_sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) {
      if (a.utility != b.utility) return a.utility > b.utility;
      return a.risk < b.risk;
    });
  }
  return choices_of(field, candidates, scored, config.alternatives + 1);
}

std::vector<ViewpointChoice> pareto_front(const RiskField& field,
                                          const std::vector<ViewpointCandidate>& candidates,
                                          const ScalarField& reward,
                                          const SelectionConfig& config) {
  std::vector<Scored> scored = score(field, candidates, reward, config);
  std::stable_sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) {
    if (a.risk != b.risk) return a.risk < b.risk;
    return a.reward > b.reward;
  });
  // By increasing risk, each candidate on the front has a higher reward than all before it.
  std::vector<Scored> front;
  for (const Scored& candidate : scored) {
    if (front.empty() || candidate.reward > front.back().reward) front.push_back(candidate);
  }
  return choices_of(field, candidates, front, front.size());
}

}  // namespace tava
