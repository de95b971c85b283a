// Rejecting distracted trials: times far from their group's median, by the scaled median
// absolute deviation, as MATLAB's isoutlier(t, 'median') defines it (the paper's analysis).
#pragma once

#include <cstddef>
#include <vector>

#include "tava/viewpoint/study_data.hpp"

namespace tava {

struct OutlierConfig {
  double threshold = 3.0;     // scaled MADs from the group's median beyond which a time is out
  double mad_scale = 1.4826;  // scaled MAD = mad_scale · MAD; 1.4826 makes it the standard
                              // deviation for normal data (MATLAB: -1/(sqrt(2)·erfcinv(3/2)))
};

// The median; the mean of the middle two for an even count. `values` must not be empty.
double median(std::vector<double> values);

// mad_scale · median(|x - median(x)|).
double scaled_median_absolute_deviation(const std::vector<double>& values, double mad_scale);

struct OutlierRejection {
  std::size_t trial = 0;      // index into TrialTable::trials
  double median_s = 0.0;      // the median time of the trial's (affordance, viewpoint) group
  double scaled_mad_s = 0.0;  // that group's scaled MAD
};

// The trials whose time lies more than threshold · scaled MAD from the median time of their
// (affordance, viewpoint) group: |t - median| > threshold · scaled MAD, strictly. As in MATLAB,
// a group whose MAD is 0 (more than half its times equal) rejects every time that differs from
// the median at all, and a group of one or two trials never rejects anything. In trial order.
std::vector<OutlierRejection> time_outliers(const TrialTable& trials,
                                            const OutlierConfig& config = {});

}  // namespace tava
