#include "tava/assist/flight_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tava {

double cross_track_error(const Vec3& point, const std::vector<Vec3>& path) {
  if (path.empty()) throw std::invalid_argument("cross_track_error: empty path");
  double best = (point - path.front()).norm();
  for (std::size_t n = 1; n < path.size(); ++n) {
    const Vec3 segment = path[n] - path[n - 1];
    const double length_squared = segment.squaredNorm();
    double t = 0.0;
    if (length_squared > 0.0) {
      t = std::clamp((point - path[n - 1]).dot(segment) / length_squared, 0.0, 1.0);
    }
    best = std::min(best, (point - (path[n - 1] + t * segment)).norm());
  }
  return best;
}

void ErrorSummary::add(double value) {
  sum += value;
  max = std::max(max, value);
  ++count;
}

double trajectory_smoothness(const std::vector<Vec3>& trajectory, double step) {
  if (!(step > 0.0)) throw std::invalid_argument("trajectory_smoothness: step must be > 0");
  // Resample: walk the polyline and drop a point every `step` metres of travel.
  std::vector<Vec3> samples;
  if (trajectory.empty()) return 0.0;
  samples.push_back(trajectory.front());
  double carried = 0.0;  // travel since the last sample
  for (std::size_t n = 1; n < trajectory.size(); ++n) {
    Vec3 from = trajectory[n - 1];
    const Vec3& to = trajectory[n];
    double remaining = (to - from).norm();
    while (carried + remaining >= step) {
      const double advance = step - carried;
      from += (to - from) * (advance / remaining);
      remaining -= advance;
      samples.push_back(from);
      carried = 0.0;
    }
    carried += remaining;
  }
  if (samples.size() < 3) return 0.0;
  double angle_sum = 0.0;
  for (std::size_t n = 2; n < samples.size(); ++n) {
    const Vec3 a = samples[n - 1] - samples[n - 2];
    const Vec3 b = samples[n] - samples[n - 1];
    const double cosine = std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0);
    angle_sum += std::acos(cosine);
  }
  return angle_sum / static_cast<double>(samples.size() - 2);
}

}  // namespace tava
