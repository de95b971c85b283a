// Random samples and tree checks for the clustering tests and benchmarks (header only).
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <random>
#include <vector>

#include "tava/core/random.hpp"
#include "tava/viewpoint/linkage.hpp"

namespace tava::test_support {

// Two small trees whose clusters and inconsistency coefficients are worked out by hand (and
// confirmed with SciPy): 10, 4, 1, 0 on a line merge at 1, 3.5 and 25/3 ...
inline const Linkage kLine = {{2, 3, 1.0, 2}, {1, 4, 3.5, 3}, {0, 5, 25.0 / 3.0, 4}};
// ... and 0, 1, 10, 11, 30, 31.5, 5 on a line.
inline const Linkage kSeven = {{0, 1, 1.0, 2}, {2, 3, 1.0, 2},  {4, 5, 1.5, 2},
                               {6, 7, 4.5, 3}, {8, 10, 8.5, 5}, {9, 11, 25.35, 7}};

// n samples in `dims` dimensions, each coordinate standard normal (no ties, almost surely).
inline Eigen::MatrixXd normal_samples(int n, int dims, Rng& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd samples(n, dims);
  for (Eigen::Index i = 0; i < samples.size(); ++i) samples.data()[i] = normal(rng);
  return samples;
}

// n samples with integer coordinates in [0, range): many equal distances, some equal points.
inline Eigen::MatrixXd integer_samples(int n, int dims, int range, Rng& rng) {
  std::uniform_int_distribution<int> value(0, range - 1);
  Eigen::MatrixXd samples(n, dims);
  for (Eigen::Index i = 0; i < samples.size(); ++i) samples.data()[i] = value(rng);
  return samples;
}

// The leaves under each tree node 0 .. 2n-2, sorted.
inline std::vector<std::vector<int>> leaves_of_nodes(const Linkage& linkage) {
  const int n = static_cast<int>(linkage.size()) + 1;
  std::vector<std::vector<int>> leaves(2 * n - 1);
  for (int leaf = 0; leaf < n; ++leaf) leaves[leaf] = {leaf};
  for (int k = 0; k + 1 < n; ++k) {
    std::vector<int>& merged = leaves[n + k];
    merged = leaves[linkage[k].first];
    merged.insert(merged.end(), leaves[linkage[k].second].begin(), leaves[linkage[k].second].end());
    std::sort(merged.begin(), merged.end());
  }
  return leaves;
}

// The cophenetic distance of every pair of leaves (full n x n matrix).
inline Eigen::MatrixXd cophenetic_matrix(const Linkage& linkage) {
  const int n = static_cast<int>(linkage.size()) + 1;
  const std::vector<std::vector<int>> leaves = leaves_of_nodes(linkage);
  Eigen::MatrixXd cophenetic = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k + 1 < n; ++k) {
    for (const int a : leaves[linkage[k].first]) {
      for (const int b : leaves[linkage[k].second]) {
        cophenetic(a, b) = cophenetic(b, a) = linkage[k].height;
      }
    }
  }
  return cophenetic;
}

// The properties every SciPy-convention linkage of n samples has: n - 1 merges, heights not
// decreasing, each id used once and only after it was made, smaller id first, sizes adding up.
inline void expect_valid_tree(const Linkage& linkage, int n) {
  ASSERT_EQ(static_cast<int>(linkage.size()), std::max(n - 1, 0));
  EXPECT_NO_THROW(check_linkage(linkage));
  std::vector<int> uses(2 * n - 1, 0);
  for (int k = 0; k + 1 < n; ++k) {
    const Merge& merge = linkage[k];
    EXPECT_LT(merge.first, merge.second) << "merge " << k;
    EXPECT_LT(merge.second, n + k) << "merge " << k;
    ++uses[merge.first];
    ++uses[merge.second];
    if (k > 0) {
      EXPECT_LE(linkage[k - 1].height, merge.height) << "merge " << k;
    }
  }
  for (int id = 0; id + 1 < 2 * n - 1; ++id) EXPECT_EQ(uses[id], 1) << "id " << id;
  if (n > 0) {
    EXPECT_EQ(uses[2 * n - 2], 0) << "the root";
  }
  if (n > 1) {
    EXPECT_EQ(linkage.back().size, n);
  }
}

}  // namespace tava::test_support
