// Pairwise distances and UPGMA: hand-worked examples, SciPy's tie rules, properties on random
// data, and the fast nearest-neighbour chain against the O(n^3) textbook reference.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "tava/core/random.hpp"
#include "tava/viewpoint/linkage.hpp"
#include "viewpoint/linkage_reference.hpp"
#include "viewpoint/linkage_test_support.hpp"

namespace tava {
namespace {

using test_support::cophenetic_matrix;
using test_support::expect_valid_tree;
using test_support::integer_samples;
using test_support::leaves_of_nodes;
using test_support::normal_samples;

Eigen::MatrixXd column(std::vector<double> values) {
  return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// Heights compared exactly: every expected value below is exact in binary or computed by the
// same expression the algorithm uses.
void expect_linkage(const Linkage& actual, const std::vector<Merge>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(actual[k].first, expected[k].first) << "merge " << k;
    EXPECT_EQ(actual[k].second, expected[k].second) << "merge " << k;
    EXPECT_DOUBLE_EQ(actual[k].height, expected[k].height) << "merge " << k;
    EXPECT_EQ(actual[k].size, expected[k].size) << "merge " << k;
  }
}

Linkage linkage_of(const Eigen::MatrixXd& samples,
                   DistanceMetric metric = DistanceMetric::kEuclidean) {
  return average_linkage(pairwise_distances(samples, metric), static_cast<int>(samples.rows()));
}

// --- distances ---------------------------------------------------------------------------

TEST(PairwiseDistances, EuclideanInPdistOrder) {
  Eigen::MatrixXd samples(3, 2);
  samples << 0, 0, 3, 4, 6, 8;
  EXPECT_EQ(pairwise_distances(samples, DistanceMetric::kEuclidean),
            (std::vector<double>{5, 10, 5}));
}

TEST(PairwiseDistances, StandardizedDividesByVarianceAndSkipsZeroSpread) {
  // Variances 1 and 4 (n - 1); the third column is constant, like the study's fixed radius.
  Eigen::MatrixXd samples(3, 3);
  samples << 0, 0, 1.5, 1, 2, 1.5, 2, 4, 1.5;
  const std::vector<double> distances =
      pairwise_distances(samples, DistanceMetric::kStandardizedEuclidean);
  ASSERT_EQ(distances.size(), 3u);
  EXPECT_DOUBLE_EQ(distances[0], std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(distances[1], std::sqrt(8.0));
  EXPECT_DOUBLE_EQ(distances[2], std::sqrt(2.0));
}

TEST(PairwiseDistances, CondensedIndexMatchesThePairs) {
  Rng rng = make_rng(11);
  const Eigen::MatrixXd samples = normal_samples(9, 3, rng);
  const std::vector<double> distances = pairwise_distances(samples, DistanceMetric::kEuclidean);
  const int n = 9;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double direct = (samples.row(i) - samples.row(j)).norm();
      EXPECT_NEAR(distances[n * i - i * (i + 1) / 2 + (j - i - 1)], direct, 1e-14);
    }
  }
}

TEST(PairwiseDistances, EdgeCasesAndBadInput) {
  EXPECT_TRUE(pairwise_distances(Eigen::MatrixXd::Ones(1, 3), DistanceMetric::kEuclidean).empty());
  EXPECT_TRUE(
      pairwise_distances(Eigen::MatrixXd::Ones(1, 3), DistanceMetric::kStandardizedEuclidean)
          .empty());
  // Every column constant: no column contributes, every distance is 0.
  EXPECT_EQ(pairwise_distances(Eigen::MatrixXd::Constant(3, 2, 0.1),
                               DistanceMetric::kStandardizedEuclidean),
            (std::vector<double>{0, 0, 0}));
  EXPECT_THROW(pairwise_distances(Eigen::MatrixXd(0, 2), DistanceMetric::kEuclidean),
               std::invalid_argument);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Zero(3, 2);
  bad(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(pairwise_distances(bad, DistanceMetric::kEuclidean), std::invalid_argument);
  bad(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(pairwise_distances(bad, DistanceMetric::kStandardizedEuclidean),
               std::invalid_argument);
  bad(1, 1) = 1e200;  // finite, but its square is not
  EXPECT_THROW(pairwise_distances(bad, DistanceMetric::kEuclidean), std::invalid_argument);
}

TEST(ColumnVariances, SampleVarianceAndExactZeroForConstantColumns) {
  Eigen::MatrixXd samples(4, 3);
  samples << 1, 0.1, 5, 2, 0.1, 5, 3, 0.1, 5, 4, 0.1, 5;
  const Eigen::VectorXd variances = column_variances(samples);
  EXPECT_DOUBLE_EQ(variances[0], 5.0 / 3.0);
  // 0.1 summed four times and divided by 4 is not 0.1; the spread is still exactly zero.
  EXPECT_EQ(variances[1], 0.0);
  EXPECT_EQ(variances[2], 0.0);
  EXPECT_EQ(column_variances(Eigen::MatrixXd::Ones(1, 2)), Eigen::VectorXd::Zero(2));
}

TEST(ColumnVariances, SumsAsNumPyDoes) {
  // numpy.var(x.reshape(-1, 1), axis=0, ddof=1) sums a lone column pairwise (8 lanes): it gives
  // ...181, where summing in row order gives ...183. Beside another column, NumPy sums each
  // column in row order.
  const std::vector<double> values = {5.1, 9.5, 1.4, 9.5, 3.1, 4.2, 8.3, 4.1, 5.5, 0.3, 7.5, 5.4};
  EXPECT_EQ(column_variances(column(values))[0], 8.809318181818181);
  Eigen::MatrixXd two(12, 2);
  two.col(0) = column(values);
  two.col(1).setZero();
  EXPECT_EQ(column_variances(two)[0], 8.809318181818183);
}

// --- hand-worked linkages ------------------------------------------------------------------

TEST(AverageLinkage, PointsOnALine) {
  // 10, 4, 1, 0: {1,0} at 1; {4} joins at (3 + 4) / 2; {10} at (6 + 9 + 10) / 3.
  expect_linkage(linkage_of(column({10, 4, 1, 0})),
                 {{2, 3, 1.0, 2}, {1, 4, 3.5, 3}, {0, 5, 25.0 / 3.0, 4}});
}

TEST(AverageLinkage, TextbookFiveTaxa) {
  // The UPGMA example of Wikipedia ("UPGMA", 5S ribosomal RNA of a..e): a,b at 17; e joins
  // at (23 + 21) / 2 = 22; c,d at 28; the root at ((2*25.5 + 39) / 3 + (2*32.5 + 43) / 3) / 2.
  const std::vector<double> distances = {17, 21, 31, 23, 30, 34, 21, 28, 39, 43};
  expect_linkage(average_linkage(distances, 5),
                 {{0, 1, 17, 2}, {4, 5, 22, 3}, {2, 3, 28, 2}, {6, 7, 33, 5}});
}

TEST(AverageLinkage, SortsTheChainsMergesAndRelabels) {
  // The chain from sample 0 merges {0,1} at 1 before {2,3} at 0.5; sorted, {2,3} becomes 4,
  // {0,1} becomes 5, and the root names them smaller first.
  expect_linkage(linkage_of(column({0, 1, 10, 10.5})),
                 {{2, 3, 0.5, 2}, {0, 1, 1.0, 2}, {4, 5, 9.75, 4}});
}

TEST(AverageLinkage, SmallCounts) {
  EXPECT_TRUE(average_linkage(std::vector<double>{}, 1).empty());
  expect_linkage(average_linkage(std::vector<double>{2.5}, 2), {{0, 1, 2.5, 2}});
  std::vector<double> distances = {17, 21, 31, 23, 30, 34, 21, 28, 39, 43};
  const Linkage copied = average_linkage(distances, 5);
  const Linkage moved = average_linkage(std::move(distances), 5);
  ASSERT_EQ(moved.size(), copied.size());
  for (std::size_t k = 0; k < moved.size(); ++k) EXPECT_EQ(moved[k].height, copied[k].height);
}

// SciPy's tie rules (see linkage.cpp), worked by hand and confirmed with SciPy 1.10.
TEST(AverageLinkage, TiesBreakAsSciPy) {
  // Four equal points: the chain always takes the lowest live index.
  expect_linkage(average_linkage(std::vector<double>(6, 0.0), 4),
                 {{0, 1, 0, 2}, {2, 4, 0, 3}, {3, 5, 0, 4}});
  // The unit square 0 (0,0), 1 (1,0), 2 (0,1), 3 (1,1): 0's nearest is 1 (lower index than 2);
  // then from {0,1} both 2 and 3 are at (1 + sqrt 2) / 2, 2 wins, and 2's nearest is 3.
  Eigen::MatrixXd square(4, 2);
  square << 0, 0, 1, 0, 0, 1, 1, 1;
  const double diagonal_mean = (1.0 + std::sqrt(2.0)) / 2.0;
  expect_linkage(linkage_of(square), {{0, 1, 1, 2}, {2, 3, 1, 2}, {4, 5, diagonal_mean, 4}});
}

TEST(AverageLinkage, RejectsBadInput) {
  EXPECT_THROW(average_linkage(std::vector<double>{}, 0), std::invalid_argument);
  EXPECT_THROW(average_linkage(std::vector<double>{1, 2}, 3), std::invalid_argument);
  EXPECT_THROW(average_linkage(std::vector<double>{1}, 1), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : {nan, inf, -1.0, std::numeric_limits<double>::max()}) {
    EXPECT_THROW(average_linkage(std::vector<double>{1, bad, 1}, 3), std::invalid_argument) << bad;
  }
}

TEST(CheckLinkage, RejectsMalformedTrees) {
  EXPECT_NO_THROW(check_linkage({}));
  EXPECT_NO_THROW(check_linkage({{0, 1, 1, 2}, {2, 3, 2, 3}}));
  EXPECT_THROW(check_linkage({{0, 0, 1, 2}}), std::invalid_argument);                // itself
  EXPECT_THROW(check_linkage({{0, 3, 1, 2}, {1, 2, 2, 2}}), std::invalid_argument);  // too early
  EXPECT_THROW(check_linkage({{0, 1, 1, 2}, {1, 3, 2, 3}}), std::invalid_argument);  // used twice
  EXPECT_THROW(check_linkage({{0, 1, 1, 3}}), std::invalid_argument);                // size
  EXPECT_THROW(check_linkage({{0, 1, -1, 2}}), std::invalid_argument);               // height
  EXPECT_THROW(check_linkage({{0, -1, 1, 2}}), std::invalid_argument);
}

// --- properties on random data -------------------------------------------------------------

void expect_ultrametric(const Linkage& linkage) {
  const Eigen::MatrixXd cophenetic = cophenetic_matrix(linkage);
  const Eigen::Index n = cophenetic.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index k = 0; k < n; ++k) {
        ASSERT_LE(cophenetic(i, k), std::max(cophenetic(i, j), cophenetic(j, k)))
            << i << " " << j << " " << k;
      }
    }
  }
}

TEST(AverageLinkage, RandomSamplesGiveValidUltrametricTrees) {
  Rng rng = make_rng(2024);
  for (const int n : {2, 3, 7, 40, 120}) {
    for (const int dims : {1, 3, 5}) {
      for (const DistanceMetric metric :
           {DistanceMetric::kEuclidean, DistanceMetric::kStandardizedEuclidean}) {
        SCOPED_TRACE(testing::Message() << "n " << n << " dims " << dims);
        const Linkage linkage = linkage_of(normal_samples(n, dims, rng), metric);
        expect_valid_tree(linkage, n);
        if (n <= 40) expect_ultrametric(linkage);
      }
    }
  }
}

TEST(AverageLinkage, TiesAndDuplicatesGiveValidUltrametricTrees) {
  Rng rng = make_rng(7);
  for (const int n : {5, 30, 90}) {
    for (const int dims : {1, 2, 4}) {
      SCOPED_TRACE(testing::Message() << "n " << n << " dims " << dims);
      // Integer grids: many equal distances and, with a small range, equal points.
      Eigen::MatrixXd samples = integer_samples(n, dims, 3, rng);
      // Repeated rows on top: the second half copies the first.
      for (int row = n / 2; row < n; ++row) {
        if (row % 2 == 0) samples.row(row) = samples.row(row - n / 2);
      }
      for (const DistanceMetric metric :
           {DistanceMetric::kEuclidean, DistanceMetric::kStandardizedEuclidean}) {
        const Linkage linkage = linkage_of(samples, metric);
        expect_valid_tree(linkage, n);
        if (n <= 30) expect_ultrametric(linkage);
      }
    }
  }
}

TEST(AverageLinkage, EqualsTheTextbookReference) {
  Rng rng = make_rng(99);
  for (const int n : {2, 3, 5, 17, 60, 150, 300}) {
    for (const int dims : {1, 2, 4}) {
      SCOPED_TRACE(testing::Message() << "n " << n << " dims " << dims);
      const std::vector<double> distances =
          pairwise_distances(normal_samples(n, dims, rng), DistanceMetric::kStandardizedEuclidean);
      const Linkage fast = average_linkage(distances, n);
      const Linkage slow = reference::average_linkage(distances, n);
      ASSERT_EQ(fast.size(), slow.size());
      const auto fast_leaves = leaves_of_nodes(fast);
      const auto slow_leaves = leaves_of_nodes(slow);
      for (int k = 0; k + 1 < n; ++k) {
        EXPECT_NEAR(fast[k].height, slow[k].height, 1e-12 * std::max(1.0, slow[k].height));
        EXPECT_EQ(fast[k].size, slow[k].size);
        EXPECT_EQ(fast_leaves[n + k], slow_leaves[n + k]) << "merge " << k;
      }
    }
  }
}

}  // namespace
}  // namespace tava
