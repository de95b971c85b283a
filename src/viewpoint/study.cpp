#include "tava/viewpoint/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <set>

#include "tava/core/error.hpp"
#include "tava/io/number_text.hpp"

namespace tava {
namespace {

// Names in order of first appearance.
template <typename NameOf>
std::vector<std::string> first_appearances(const std::vector<Trial>& trials, NameOf name_of) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const Trial& trial : trials) {
    if (seen.insert(name_of(trial)).second) names.push_back(name_of(trial));
  }
  return names;
}

// The trials of the subjects not excluded, and where each came from in the full table.
struct KeptTrials {
  TrialTable table;
  std::vector<std::size_t> original;
};

KeptTrials without_excluded(const TrialTable& trials, const std::vector<std::string>& excluded) {
  const std::set<std::string> excluded_set(excluded.begin(), excluded.end());
  for (const std::string& subject : excluded_set) {
    const bool present = std::any_of(trials.trials.begin(), trials.trials.end(),
                                     [&](const Trial& t) { return t.subject == subject; });
    if (!present) {
      throw InputError(trials.source, "excluded subject " + quoted(subject) + " has no trials");
    }
  }
  KeptTrials kept{{trials.source, {}}, {}};
  for (std::size_t index = 0; index < trials.trials.size(); ++index) {
    if (excluded_set.count(trials.trials[index].subject) == 0) {
      kept.table.trials.push_back(trials.trials[index]);
      kept.original.push_back(index);
    }
  }
  if (kept.table.trials.empty()) {
    throw InputError(trials.source, "every subject is excluded; nothing is left to analyze");
  }
  return kept;
}

}  // namespace

StudyResult analyze_study(const TrialTable& trials, const ViewpointTable& viewpoints,
                          const StudyConfig& config) {
  const KeptTrials kept = without_excluded(trials, config.excluded_subjects);
  const std::vector<Trial>& kept_trials = kept.table.trials;

  StudyResult result;
  result.subjects_used = first_appearances(kept_trials, [](const Trial& t) { return t.subject; });
  const std::vector<double> scores = performance_scores(kept.table, config.weights);
  result.scores.assign(trials.trials.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < kept_trials.size(); ++k) result.scores[kept.original[k]] = scores[k];

  std::vector<bool> rejected(kept_trials.size(), false);
  for (OutlierRejection rejection : time_outliers(kept.table, config.outliers)) {
    rejected[rejection.trial] = true;
    rejection.trial = kept.original[rejection.trial];
    result.outliers.push_back(rejection);
  }

  const std::vector<std::string> affordances =
      first_appearances(kept_trials, [](const Trial& t) { return t.affordance; });
  for (const auto& [affordance, cutoff] : config.cutoff_by_affordance) {
    if (std::find(affordances.begin(), affordances.end(), affordance) == affordances.end()) {
      throw InputError(trials.source, "a cutoff is given for affordance " + quoted(affordance) +
                                          ", which has no trials");
    }
  }
  for (const std::string& affordance : affordances) {
    std::vector<double> sums(viewpoints.viewpoints.size(), 0.0);
    std::vector<int> counts(viewpoints.viewpoints.size(), 0);
    int first_line = 0;
    for (std::size_t k = 0; k < kept_trials.size(); ++k) {
      const Trial& trial = kept_trials[k];
      if (trial.affordance != affordance) continue;
      if (first_line == 0) first_line = trial.line;
      if (rejected[k]) continue;
      sums[trial.viewpoint] += scores[k];
      ++counts[trial.viewpoint];
    }
    AffordanceManifolds manifolds;
    manifolds.affordance = affordance;
    std::vector<Viewpoint> valued;
    for (std::size_t i = 0; i < viewpoints.viewpoints.size(); ++i) {
      if (counts[i] == 0) {
        manifolds.unobserved.push_back(i);
        continue;
      }
      manifolds.viewpoints.push_back(i);
      manifolds.values.push_back(sums[i] / counts[i]);
      manifolds.trial_counts.push_back(counts[i]);
      valued.push_back(viewpoints.viewpoints[i]);
    }
    if (valued.size() < std::max<std::size_t>(config.min_viewpoints, 2)) {
      throw InputError(trials.source, first_line,
                       fmt::format("column 'affordance': {} has trials from only {} viewpoint{}; "
                                   "clustering it needs at least {}",
                                   quoted(affordance), valued.size(), valued.size() == 1 ? "" : "s",
                                   std::max<std::size_t>(config.min_viewpoints, 2)));
    }
    ClusteringConfig clustering = config.clustering;
    if (const auto cutoff = config.cutoff_by_affordance.find(affordance);
        cutoff != config.cutoff_by_affordance.end()) {
      clustering.cutoff = cutoff->second;
    }
    manifolds.cutoff = clustering.cutoff;
    manifolds.clustering = cluster_manifolds(valued, manifolds.values, clustering);
    result.affordances.push_back(std::move(manifolds));
  }
  return result;
}

}  // namespace tava
