// Condensed pairwise distances, summed term by term in the order SciPy's pdist sums them, so
// that they equal SciPy's bit for bit (ties then break the same way in the linkage).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "tava/viewpoint/linkage.hpp"

namespace tava {
namespace {

// NumPy's pairwise summation (pairwise_sum in numpy/core/src/umath/loops_utils.h.src), which
// its add-reductions use along a contiguous axis: under 8 values in order; up to 128 in eight
// lanes combined as a tree, then the rest in order; beyond, the two halves (the first a
// multiple of 8) recursively.
double pairwise_sum(const double* values, std::size_t count) {
  if (count < 8) {
    double sum = 0.0;
    for (std::size_t i = 0; i < count; ++i) sum += values[i];
    return sum;
  }
  if (count <= 128) {
    double lanes[8];
    std::copy_n(values, 8, lanes);
    std::size_t i = 8;
    for (; i < count - count % 8; i += 8) {
      for (std::size_t lane = 0; lane < 8; ++lane) lanes[lane] += values[i + lane];
    }
    double sum = ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) +
                 ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
    for (; i < count; ++i) sum += values[i];
    return sum;
  }
  std::size_t half = count / 2;
  half -= half % 8;
  return pairwise_sum(values, half) + pairwise_sum(values + half, count - half);
}

double sequential_sum(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double value : values) sum += value;
  return sum;
}

// The squared terms of the pairs (i, i+1 .. n-1) of one row i, one column at a time: each
// inner loop is contiguous and vectorizes.
template <typename Term>
void add_terms(const double* values, std::size_t i, std::size_t run, double* sums, Term term) {
  const double value = values[i];
  for (std::size_t k = 0; k < run; ++k) sums[k] += term(value - values[i + 1 + k]);
}

}  // namespace

Eigen::VectorXd column_variances(const Eigen::MatrixXd& samples) {
  const Eigen::Index rows = samples.rows();
  Eigen::VectorXd variances = Eigen::VectorXd::Zero(samples.cols());
  if (rows < 2) return variances;
  // numpy.var(X, axis=0, ddof=1) on a C-order array: mean, then the mean squared deviation
  // over n - 1, each sum over a column in row order, except for a lone column, whose
  // contiguous values NumPy sums pairwise. The same sums give its variances bit for bit.
  const bool pairwise = samples.cols() == 1;
  const auto sum = [pairwise](const std::vector<double>& values) {
    return pairwise ? pairwise_sum(values.data(), values.size()) : sequential_sum(values);
  };
  std::vector<double> values(static_cast<std::size_t>(rows));
  for (Eigen::Index column = 0; column < samples.cols(); ++column) {
    std::copy_n(samples.col(column).data(), rows, values.begin());
    // All equal: exactly zero spread, even where the mean's rounding would leave a trace.
    if (std::all_of(values.begin(), values.end(), [&](double v) { return v == values[0]; })) {
      continue;
    }
    const double mean = sum(values) / static_cast<double>(rows);
    for (double& value : values) value = (value - mean) * (value - mean);
    variances[column] = sum(values) / static_cast<double>(rows - 1);
  }
  return variances;
}

std::vector<double> pairwise_distances(const Eigen::MatrixXd& samples, DistanceMetric metric) {
  const Eigen::Index rows = samples.rows();
  if (rows < 1) throw std::invalid_argument("pairwise_distances: no samples");
  if (!samples.allFinite()) {
    throw std::invalid_argument("pairwise_distances: samples must be finite");
  }
  const std::size_t n = static_cast<std::size_t>(rows);
  // Starting from +0 and adding changes nothing for a first term: 0 + x == x exactly.
  std::vector<double> condensed(n * (n - 1) / 2, 0.0);
  double* row_pairs = condensed.data();

  if (metric == DistanceMetric::kEuclidean) {
    // SciPy 1.10 (pybind11 pdist) sums the squares in column order.
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const std::size_t run = n - i - 1;
      for (Eigen::Index column = 0; column < samples.cols(); ++column) {
        add_terms(samples.col(column).data(), i, run, row_pairs, [](double d) { return d * d; });
      }
      row_pairs += run;
    }
  } else {
    const Eigen::VectorXd variances = column_variances(samples);
    std::vector<Eigen::Index> spread;  // zero spread: the column contributes nothing
    for (Eigen::Index column = 0; column < samples.cols(); ++column) {
      if (variances[column] != 0.0) spread.push_back(column);
    }
    // SciPy 1.10's seuclidean (distance_impl.h, SSE2) sums (d * d) / V in two lanes, columns
    // 0, 2, 4 .. and 1, 3, 5 .. of an even count, adds the lanes, then adds the odd column
    // out. The same order here gives SciPy's distances bit for bit, so its ties are ours.
    const std::size_t paired = spread.size() - spread.size() % 2;
    std::vector<double> odd_lane(n);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const std::size_t run = n - i - 1;
      std::fill_n(odd_lane.begin(), run, 0.0);
      for (std::size_t m = 0; m < spread.size(); ++m) {
        if (m == paired) {  // the lanes are complete: add them before the last column
          for (std::size_t k = 0; k < run; ++k) row_pairs[k] += odd_lane[k];
        }
        const double variance = variances[spread[m]];
        double* lane = m < paired && m % 2 == 1 ? odd_lane.data() : row_pairs;
        add_terms(samples.col(spread[m]).data(), i, run, lane,
                  [variance](double d) { return d * d / variance; });
      }
      if (paired == spread.size()) {
        for (std::size_t k = 0; k < run; ++k) row_pairs[k] += odd_lane[k];
      }
      row_pairs += run;
    }
  }
  for (double& distance : condensed) {
    distance = std::sqrt(distance);
    if (!std::isfinite(distance)) {
      throw std::invalid_argument("pairwise_distances: a distance exceeds double's range");
    }
  }
  return condensed;
}

}  // namespace tava
