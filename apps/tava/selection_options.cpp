#include "selection_options.hpp"

#include <CLI/CLI.hpp>
#include <map>
#include <string>

namespace tava::cli {

void add_selection_options(CLI::App& command, SelectionConfig& selection) {
  const std::map<std::string, ViewpointRule> rules = {{"utility", ViewpointRule::kUtility},
                                                      {"budget", ViewpointRule::kBudget}};
  command
      .add_option("--rule", selection.rule,
                  "how the viewpoint is chosen: utility (best reward / risk, the paper's) or "
                  "budget (the highest reward within --risk-budget)")
      ->transform(CLI::CheckedTransformer(rules, CLI::ignore_case));
  command
      .add_option("--risk-budget", selection.risk_budget,
                  "with --rule budget: the most path risk accepted, from 0 to 1")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  command.add_flag("--pareto", selection.pareto_front,
                   "also report the candidates' reward-risk Pareto front (the search goes on "
                   "until the most rewarding candidates are reached)");
}

}  // namespace tava::cli
