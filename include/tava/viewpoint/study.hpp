// The whole study analysis: trials -> performance scores -> outliers out -> viewpoint values
// -> ranked manifolds per affordance (paper, "Viewpoint Quality"; docs/formats.md).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "tava/viewpoint/manifolds.hpp"
#include "tava/viewpoint/outliers.hpp"
#include "tava/viewpoint/performance.hpp"
#include "tava/viewpoint/study_data.hpp"

namespace tava {

struct StudyConfig {
  PerformanceWeights weights;   // P = 0.4·z(t) + 0.6·z(e)
  OutlierConfig outliers;       // 3 scaled MADs of the time around its group's median
  ClusteringConfig clustering;  // cutoff 1.15, depth 2, for every affordance...
  std::map<std::string, double> cutoff_by_affordance;  // ... except these (the paper: 1.14
                                                       // for traversability)
  std::vector<std::string> excluded_subjects;          // left out before scoring
  std::size_t min_viewpoints = 3;  // an affordance needs this many valued viewpoints to cluster
};

// One affordance's result. Viewpoints are those with at least one remaining trial, in the
// order of the viewpoints file; `viewpoints[k]` indexes ViewpointTable::viewpoints and is leaf
// k of the linkage.
struct AffordanceManifolds {
  std::string affordance;
  double cutoff = 0.0;  // the cutoff used
  std::vector<std::size_t> viewpoints;
  std::vector<double> values;           // |v|: mean P over the remaining subjects' trials
  std::vector<int> trial_counts;        // trials behind each value
  std::vector<std::size_t> unobserved;  // viewpoints without a remaining trial (not clustered)
  ManifoldClustering clustering;
};

struct StudyResult {
  std::vector<std::string> subjects_used;        // in order of first appearance
  std::vector<double> scores;                    // P per trial of the table; NaN for excluded ones
  std::vector<OutlierRejection> outliers;        // in trial order
  std::vector<AffordanceManifolds> affordances;  // in order of first appearance
};

// Runs the analysis. Throws InputError (naming the trials file, the line and the column) on
// an excluded subject that has no trials, on every subject being excluded, on a cutoff for an
// affordance without trials, on the scoring
// errors of performance_scores, and on an affordance with fewer than min_viewpoints valued
// viewpoints.
StudyResult analyze_study(const TrialTable& trials, const ViewpointTable& viewpoints,
                          const StudyConfig& config = {});

}  // namespace tava
