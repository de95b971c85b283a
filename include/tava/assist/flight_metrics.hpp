// Measures of how well a flight followed its path ([Xiao2018plan: reported results]).
#pragma once

#include <cstddef>
#include <vector>

#include "tava/core/types.hpp"

namespace tava {

// Distance from `point` to the nearest point of the polyline through `path` (at least one
// point; a single point is a degenerate polyline).
double cross_track_error(const Vec3& point, const std::vector<Vec3>& path);

// Running mean and maximum of a non-negative quantity.
struct ErrorSummary {
  double sum = 0.0;
  double max = 0.0;
  std::size_t count = 0;
  void add(double value);
  double mean() const { return count == 0 ? 0.0 : sum / static_cast<double>(count); }
};

// Smoothness as in the benchmarking paper: the mean angle (radians) between consecutive
// displacement vectors of a trajectory. The trajectory is first resampled every `step` metres
// of travel, so the figure does not depend on the sample rate or on hover jitter below `step`.
// Returns 0 for trajectories shorter than three steps.
double trajectory_smoothness(const std::vector<Vec3>& trajectory, double step);

}  // namespace tava
