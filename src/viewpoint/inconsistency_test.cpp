// The inconsistency statistics: hand-worked trees, edge cases, and the fast walk against
// explicit subtree walks on random trees.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "tava/core/random.hpp"
#include "tava/viewpoint/linkage.hpp"
#include "viewpoint/linkage_reference.hpp"
#include "viewpoint/linkage_test_support.hpp"

namespace tava {
namespace {

// 10, 4, 1, 0 on a line: merges at 1, 3.5 and 25/3 (linkage_test.cpp).
using test_support::kLine;
// 0, 1, 10, 11, 30, 31.5, 5 on a line.
using test_support::kSeven;

void expect_row(const Inconsistency& row, double mean, double std, int count, double coefficient) {
  EXPECT_NEAR(row.mean, mean, 1e-12);
  EXPECT_NEAR(row.std, std, 1e-12);
  EXPECT_EQ(row.count, count);
  EXPECT_NEAR(row.coefficient, coefficient, 1e-12);
}

TEST(Inconsistency, HandWorkedLine) {
  const std::vector<Inconsistency> depth2 = inconsistency(kLine, 2);
  ASSERT_EQ(depth2.size(), 3u);
  expect_row(depth2[0], 1.0, 0.0, 1, 0.0);  // one link: std 0, coefficient 0
  // Two links a > b: mean (a+b)/2, std (a-b)/sqrt 2, coefficient always 1/sqrt 2.
  expect_row(depth2[1], 2.25, 2.5 / std::sqrt(2.0), 2, 1.0 / std::sqrt(2.0));
  expect_row(depth2[2], (25.0 / 3.0 + 3.5) / 2.0, (25.0 / 3.0 - 3.5) / std::sqrt(2.0), 2,
             1.0 / std::sqrt(2.0));
  // Depth 3 reaches all three links from the root: 25/3, 7/2, 1; mean 77/18; the squared
  // deviations (73^2 + 14^2 + 59^2) / 18^2 = 9006 / 324 over n - 1 = 2.
  const std::vector<Inconsistency> depth3 = inconsistency(kLine, 3);
  const double std3 = std::sqrt(9006.0 / 324.0 / 2.0);
  expect_row(depth3[2], 77.0 / 18.0, std3, 3, (73.0 / 18.0) / std3);
}

TEST(Inconsistency, HandWorkedSeven) {
  const std::vector<Inconsistency> rows = inconsistency(kSeven, 2);
  expect_row(rows[2], 1.5, 0.0, 1, 0.0);
  expect_row(rows[3], 2.75, 3.5 / std::sqrt(2.0), 2, 1.0 / std::sqrt(2.0));
  // Merge 4 over 8 (height 1) and 10 (height 4.5): 8.5, 1, 4.5 in post-order.
  const double mean4 = 14.0 / 3.0;
  const double std4 = std::sqrt(
      (std::pow(8.5 - mean4, 2) + std::pow(1 - mean4, 2) + std::pow(4.5 - mean4, 2)) / 2.0);
  expect_row(rows[4], mean4, std4, 3, (8.5 - mean4) / std4);
}

TEST(Inconsistency, DepthOneAndDepthBeyondTheTree) {
  for (const Inconsistency& row : inconsistency(kSeven, 1)) {
    expect_row(row, row.mean, 0.0, 1, 0.0);
  }
  const std::vector<Inconsistency> everything = inconsistency(kSeven, 100);
  EXPECT_EQ(everything.back().count, 6);
  EXPECT_NEAR(everything.back().mean, (1 + 1 + 1.5 + 4.5 + 8.5 + 25.35) / 6.0, 1e-12);
}

TEST(Inconsistency, EqualHeightsGiveZeroStd) {
  const Linkage flat = {{0, 1, 2.0, 2}, {2, 3, 2.0, 2}, {4, 5, 2.0, 4}};
  for (const Inconsistency& row : inconsistency(flat, 3)) {
    EXPECT_EQ(row.std, 0.0);
    EXPECT_EQ(row.coefficient, 0.0);
  }
  EXPECT_TRUE(inconsistency({}, 2).empty());
}

TEST(Inconsistency, RejectsBadInput) {
  EXPECT_THROW(inconsistency(kLine, 0), std::invalid_argument);
  EXPECT_THROW(inconsistency({{0, 1, 1.0, 2}, {1, 2, 2.0, 3}}, 2), std::invalid_argument);
}

TEST(Inconsistency, EqualsExplicitSubtreeWalks) {
  Rng rng = make_rng(5);
  for (const int n : {2, 3, 10, 64, 200}) {
    const Linkage linkage = average_linkage(
        pairwise_distances(test_support::normal_samples(n, 3, rng), DistanceMetric::kEuclidean), n);
    for (const int depth : {1, 2, 3, 5, 50}) {
      SCOPED_TRACE(testing::Message() << "n " << n << " depth " << depth);
      const std::vector<Inconsistency> fast = inconsistency(linkage, depth);
      const std::vector<Inconsistency> slow = reference::inconsistency(linkage, depth);
      ASSERT_EQ(fast.size(), slow.size());
      for (std::size_t k = 0; k < fast.size(); ++k) {
        EXPECT_EQ(fast[k].count, slow[k].count) << k;
        EXPECT_NEAR(fast[k].mean, slow[k].mean, 1e-12 * std::max(1.0, slow[k].mean)) << k;
        EXPECT_NEAR(fast[k].std, slow[k].std, 1e-10 * std::max(1.0, slow[k].mean)) << k;
        EXPECT_NEAR(fast[k].coefficient, slow[k].coefficient, 1e-9) << k;
      }
    }
  }
}

}  // namespace
}  // namespace tava
