#include "tava/risk/risk_evaluator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tava {
namespace {

// 1 − exp(log_survival), accurate for risks near 0 (expm1) and exactly 1 at −inf. Subtracting
// from 0.0 keeps a zero risk +0 (a negated expm1(0) would print as -0).
double risk_from_log_survival(double log_survival) { return 0.0 - std::expm1(log_survival); }

void require_probability(double value, const std::string& where) {
  if (!(value >= 0.0 && value <= 1.0)) {  // false for NaN too
    throw std::invalid_argument(where + ": must be a probability in [0, 1], got " +
                                std::to_string(value));
  }
}

// Completes a state whose element_risk is filled in.
void finish_state(StateRisk& state) {
  double sum = 0.0;
  for (const double r : state.element_risk) {
    sum += std::log1p(-r);
  }
  state.log_survival = sum;
  state.state_risk = risk_from_log_survival(sum);
}

void finish_path(PathRisk& path) {
  double sum = 0.0;
  for (const StateRisk& state : path.states) {
    sum += state.log_survival;
  }
  path.log_survival = sum;
  path.risk = risk_from_log_survival(sum);
}

}  // namespace

PathRisk evaluate_path_risk(const RiskModel& model, std::span<const RiskState> path) {
  PathRisk result;
  result.states.resize(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::span<const RiskState> prefix = path.first(i + 1);
    StateRisk& state = result.states[i];
    state.element_risk.resize(model.element_count());
    for (std::size_t k = 0; k < model.element_count(); ++k) {
      const RiskElement& element = model.element(k);
      const std::size_t history = element.history();
      // Pass only what the element reads, as a planner would.
      state.element_risk[k] =
          element.probability(history >= prefix.size() ? prefix : prefix.last(history));
    }
    finish_state(state);
  }
  finish_path(result);
  return result;
}

PathRisk evaluate_risk_table(const std::vector<std::vector<double>>& element_risk) {
  PathRisk result;
  result.states.resize(element_risk.size());
  for (std::size_t i = 0; i < element_risk.size(); ++i) {
    for (std::size_t k = 0; k < element_risk[i].size(); ++k) {
      require_probability(element_risk[i][k], "evaluate_risk_table: state " + std::to_string(i) +
                                                  ", element " + std::to_string(k));
    }
    result.states[i].element_risk = element_risk[i];
    finish_state(result.states[i]);
  }
  finish_path(result);
  return result;
}

double combine_risks(std::span<const double> probabilities) {
  double sum = 0.0;
  for (std::size_t i = 0; i < probabilities.size(); ++i) {
    require_probability(probabilities[i], "combine_risks: probability " + std::to_string(i));
    sum += std::log1p(-probabilities[i]);
  }
  return risk_from_log_survival(sum);
}

}  // namespace tava
