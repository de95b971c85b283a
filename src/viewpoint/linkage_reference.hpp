// Slow, obviously correct versions of the clustering kernels, for tests and benchmarks to
// compare the fast ones against. Private to the viewpoint module; not part of libtava's
// interface.
#pragma once

#include <vector>

#include "tava/viewpoint/linkage.hpp"

namespace tava::reference {

// UPGMA by the textbook: on the full matrix of leaf distances, repeatedly merge the globally
// closest pair of clusters, every cluster distance recomputed as the mean over all leaf pairs;
// O(n^3). Ties go to the first pair in (cluster id, cluster id) order. Merges in the order
// made (k-th creates n + k), smaller id first.
Linkage average_linkage(const std::vector<double>& condensed, int sample_count);

// The inconsistency statistics by explicit subtree walks: the heights of the merge and of the
// merges up to depth - 1 levels below it; mean, and the two-pass standard deviation (n - 1).
std::vector<Inconsistency> inconsistency(const Linkage& linkage, int depth);

// The flat clusters of fcluster(criterion='inconsistent') as a partition: a merge holds its
// leaves together when it and every merge below it have coefficient <= cutoff. Labels number
// the clusters by their lowest sample (sample 0 is in cluster 1), not in SciPy's order.
std::vector<int> flat_clusters_by_inconsistency(const Linkage& linkage, double cutoff, int depth);

// The same partition numbering for any labels: clusters renumbered by their lowest sample.
std::vector<int> canonical_labels(const std::vector<int>& labels);

}  // namespace tava::reference
