// The risk of a path, exactly as [Xiao2019phd: Eq 3.7] defines it:
//   risk(P) = 1 − Π_i Π_k (1 − r_k(s_0..s_i)),
// with the per-state, per-element breakdown. Products are taken as sums of log1p(−r), so many
// small probabilities lose no accuracy (a naive product of 1 − 1e-18 is exactly 1).
#pragma once

#include <span>
#include <vector>

#include "tava/risk/risk_element.hpp"
#include "tava/risk/risk_model.hpp"

namespace tava {

struct StateRisk {
  std::vector<double> element_risk;  // r_k at this state, in the model's element order
  double state_risk = 0.0;           // 1 − Π_k (1 − r_k)
  double log_survival = 0.0;         // Σ_k log(1 − r_k) = log(1 − state_risk), ≤ 0
};

struct PathRisk {
  double risk = 0.0;          // 1 − Π_i Π_k (1 − r_k)
  double log_survival = 0.0;  // log(1 − risk), ≤ 0: minus the planner's path cost
  std::vector<StateRisk> states;
};

// Evaluates every element of `model` at every state of `path` (each on its prefix). An empty
// path has risk 0. Element names for the breakdown are model.element_names().
PathRisk evaluate_path_risk(const RiskModel& model, std::span<const RiskState> path);

// The same from given probabilities: element_risk[i][k] is r_k at state i (the worked examples
// of [Xiao2020risk: elements to probabilities] and [Xiao2020tava: the staircase demonstration]).
// Rows may differ in length. Throws std::invalid_argument for a probability outside [0, 1] or NaN,
// naming its state and column.
PathRisk evaluate_risk_table(const std::vector<std::vector<double>>& element_risk);

// 1 − Π (1 − p) over `probabilities`, each in [0, 1] (std::invalid_argument otherwise).
double combine_risks(std::span<const double> probabilities);

}  // namespace tava
