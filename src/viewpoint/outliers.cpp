#include "tava/viewpoint/outliers.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace tava {

double median(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("median of no values");
  const std::size_t half = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + half, values.end());
  const double upper = values[half];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + half);
  return (lower + upper) / 2.0;
}

double scaled_median_absolute_deviation(const std::vector<double>& values, double mad_scale) {
  const double centre = median(values);
  std::vector<double> deviations;
  deviations.reserve(values.size());
  for (const double value : values) deviations.push_back(std::abs(value - centre));
  return mad_scale * median(std::move(deviations));
}

std::vector<OutlierRejection> time_outliers(const TrialTable& trials, const OutlierConfig& config) {
  std::map<std::pair<std::string, std::size_t>, std::vector<std::size_t>> groups;
  for (std::size_t index = 0; index < trials.trials.size(); ++index) {
    const Trial& trial = trials.trials[index];
    groups[{trial.affordance, trial.viewpoint}].push_back(index);
  }
  std::vector<OutlierRejection> rejected;
  for (const auto& [group, members] : groups) {
    std::vector<double> times;
    times.reserve(members.size());
    for (const std::size_t index : members) times.push_back(trials.trials[index].time_s);
    const double centre = median(times);
    const double scaled_mad = scaled_median_absolute_deviation(times, config.mad_scale);
    for (const std::size_t index : members) {
      if (std::abs(trials.trials[index].time_s - centre) > config.threshold * scaled_mad) {
        rejected.push_back({index, centre, scaled_mad});
      }
    }
  }
  std::sort(rejected.begin(), rejected.end(),
            [](const OutlierRejection& a, const OutlierRejection& b) { return a.trial < b.trial; });
  return rejected;
}

}  // namespace tava
