// The study's performance score (paper Eq. "performance"): how well a subject did a task from
// a viewpoint, in that subject's own standard units, so fast and slow subjects count alike.
#pragma once

#include <vector>

#include "tava/viewpoint/study_data.hpp"

namespace tava {

struct PerformanceWeights {
  double time = 0.4;    // weight of the standardized completion time (the paper's 0.4)
  double errors = 0.6;  // weight of the standardized error count (0.6: errors cost more)
};

// P = time · z(t) + errors · z(e) for every trial, in order, where z standardizes by the
// subject's mean and sample standard deviation (n - 1) over all of that subject's trials (all
// affordances, all viewpoints). Lower is better. Throws InputError naming the subject and the
// line of its first trial when a subject has one trial, or when its times or its error counts
// are all equal (no spread to standardize by).
std::vector<double> performance_scores(const TrialTable& trials,
                                       const PerformanceWeights& weights = {});

}  // namespace tava
