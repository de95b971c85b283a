// Flat clusters by inconsistency: SciPy's label numbering on hand-worked trees, the extreme
// cutoffs, and the partition against the explicit definition on random trees.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "tava/core/random.hpp"
#include "tava/viewpoint/linkage.hpp"
#include "viewpoint/linkage_reference.hpp"
#include "viewpoint/linkage_test_support.hpp"

namespace tava {
namespace {

// 10, 4, 1, 0 on a line; coefficients 0, 1/sqrt 2, 1/sqrt 2 at depth 2.
using test_support::kLine;
// 0, 1, 10, 11, 30, 31.5, 5 on a line; coefficients 0, 0, 0, 0.707, 1.021, 1.107 at depth 2.
using test_support::kSeven;

using Labels = std::vector<int>;

TEST(FlatClusters, NumberedInSciPysWalkOrder) {
  // The walk goes root -> 5 -> 4 = {2,3}: cluster 1; back in 5, leaf 1 becomes 2; in the
  // root, leaf 0 becomes 3. (Confirmed with SciPy 1.10's fcluster.)
  EXPECT_EQ(flat_clusters_by_inconsistency(kLine, 0.5, 2), (Labels{3, 2, 1, 1}));
  EXPECT_EQ(flat_clusters_by_inconsistency(kLine, 1.0, 2), (Labels{1, 1, 1, 1}));
  // Root -> 9 = {4,5}: 1; -> 11 -> 8 = {2,3}: 2; -> 10 (0.707 <= 0.8) = {6, 0, 1}: 3.
  EXPECT_EQ(flat_clusters_by_inconsistency(kSeven, 0.8, 2), (Labels{3, 3, 2, 2, 1, 1, 3}));
  // At 0.5, 10 splits: {0,1} is 3, then leaf 6 alone is 4.
  EXPECT_EQ(flat_clusters_by_inconsistency(kSeven, 0.5, 2), (Labels{3, 3, 2, 2, 1, 1, 4}));
  EXPECT_EQ(flat_clusters_by_inconsistency(kSeven, 1.15, 2), (Labels(7, 1)));
}

TEST(FlatClusters, ExtremeCutoffs) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(flat_clusters_by_inconsistency(kLine, 1e300, 2), (Labels{1, 1, 1, 1}));
  EXPECT_EQ(flat_clusters_by_inconsistency(kLine, inf, 2), (Labels{1, 1, 1, 1}));
  // Below every coefficient (all >= 0): each sample alone, still numbered by the walk.
  EXPECT_EQ(flat_clusters_by_inconsistency(kLine, -1.0, 2), (Labels{4, 3, 1, 2}));
  EXPECT_EQ(flat_clusters_by_inconsistency(kLine, -inf, 2), (Labels{4, 3, 1, 2}));
  // Cutoff 0 keeps the merges whose subtrees have coefficient 0 (single links).
  EXPECT_EQ(flat_clusters_by_inconsistency(kLine, 0.0, 2), (Labels{3, 2, 1, 1}));
  // Depth 1: every coefficient is 0.
  EXPECT_EQ(flat_clusters_by_inconsistency(kSeven, 0.0, 1), (Labels(7, 1)));
}

TEST(FlatClusters, SmallTreesAndBadInput) {
  EXPECT_EQ(flat_clusters_by_inconsistency({}, 1.15, 2), (Labels{1}));
  const Linkage pair = {{0, 1, 3.0, 2}};
  EXPECT_EQ(flat_clusters_by_inconsistency(pair, 1.15, 2), (Labels{1, 1}));
  EXPECT_EQ(flat_clusters_by_inconsistency(pair, -1.0, 2), (Labels{1, 2}));
  EXPECT_THROW(flat_clusters_by_inconsistency(kLine, std::numeric_limits<double>::quiet_NaN(), 2),
               std::invalid_argument);
  EXPECT_THROW(flat_clusters_by_inconsistency(kLine, 1.0, 0), std::invalid_argument);
  EXPECT_THROW(flat_clusters_by_inconsistency({{0, 0, 1.0, 2}}, 1.0, 2), std::invalid_argument);
}

TEST(FlatClusters, PartitionEqualsTheDefinition) {
  Rng rng = make_rng(31);
  for (const int n : {2, 5, 30, 150}) {
    for (const int dims : {1, 4}) {
      const Linkage linkage =
          average_linkage(pairwise_distances(test_support::normal_samples(n, dims, rng),
                                             DistanceMetric::kStandardizedEuclidean),
                          n);
      for (const int depth : {1, 2, 3, 4}) {
        for (const double cutoff : {-1.0, 0.0, 0.5, 0.8, 1.0, 1.15, 1.5, 2.0, 1e9}) {
          SCOPED_TRACE(testing::Message() << "n " << n << " dims " << dims << " depth " << depth
                                          << " cutoff " << cutoff);
          const Labels labels = flat_clusters_by_inconsistency(linkage, cutoff, depth);
          EXPECT_EQ(reference::canonical_labels(labels),
                    reference::flat_clusters_by_inconsistency(linkage, cutoff, depth));
          // Labels are 1 .. k, each used.
          Labels used = labels;
          std::sort(used.begin(), used.end());
          used.erase(std::unique(used.begin(), used.end()), used.end());
          Labels expected(used.size());
          std::iota(expected.begin(), expected.end(), 1);
          EXPECT_EQ(used, expected);
          if (cutoff < 0.0) {
            EXPECT_EQ(static_cast<int>(used.size()), n);
          }
          if (cutoff > 1e6) {
            EXPECT_EQ(used.size(), 1u);
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace tava
