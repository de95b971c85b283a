// Flat clusters by the inconsistency coefficient, as
// scipy.cluster.hierarchy.fcluster(Z, t, criterion='inconsistent', depth) (SciPy 1.10,
// `_hierarchy.cluster_in` = `get_max_Rfield_for_each_cluster` + `cluster_monocrit`):
// - each merge gets the largest coefficient in its subtree (itself included), a criterion
//   that never decreases towards the root;
// - a depth-first walk from the root (first child, then second) makes the first merge it
//   enters with criterion <= cutoff the leader of a new cluster; every leaf below it gets that
//   cluster's number. A leaf reached outside any leader is a cluster of its own.
// - Numbers follow the walk: a merge's leaf children are numbered after both its subtrees,
//   first child before second. So labels are SciPy's exactly, not only the same partition.
//
// MATLAB's cluster(Z, 'cutoff', c, 'depth', d) forms the same partition (its checkcut keeps a
// merge when it and all merges below it have coefficient <= c), but numbers the clusters
// differently: labeltree numbers each cluster by the split above it (row, then side) and
// renumbers them with unique(), so its labels are a permutation of these.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "tava/viewpoint/linkage.hpp"

namespace tava {
namespace {

// SciPy's cluster_monocrit: `criterion` per merge must not decrease towards the root.
std::vector<int> cut_by_monotone_criterion(const Linkage& linkage,
                                           const std::vector<double>& criterion, double cutoff) {
  const int n = static_cast<int>(linkage.size()) + 1;
  std::vector<int> labels(n, 0);
  int cluster_count = 0;
  int leader = -1;
  struct Visit {
    int merge = 0;
    int children_done = 0;  // 0: none, 1: first, 2: both
  };
  std::vector<Visit> stack{{n - 2, 0}};
  while (!stack.empty()) {
    Visit& visit = stack.back();
    const Merge& merge = linkage[visit.merge];
    if (visit.children_done == 0 && leader == -1 && criterion[visit.merge] <= cutoff) {
      leader = visit.merge;
      ++cluster_count;
    }
    if (visit.children_done < 2) {
      const int child = visit.children_done++ == 0 ? merge.first : merge.second;
      if (child >= n) stack.push_back({child - n, 0});
      continue;
    }
    for (const int child : {merge.first, merge.second}) {
      if (child >= n) continue;
      if (leader == -1) ++cluster_count;  // a singleton
      labels[child] = cluster_count;
    }
    if (leader == visit.merge) leader = -1;
    stack.pop_back();
  }
  return labels;
}

}  // namespace

std::vector<int> flat_clusters_by_inconsistency(const Linkage& linkage, double cutoff, int depth) {
  if (std::isnan(cutoff)) throw std::invalid_argument("flat clusters: the cutoff is NaN");
  const std::vector<Inconsistency> statistics = inconsistency(linkage, depth);
  const int n = static_cast<int>(linkage.size()) + 1;
  if (n == 1) return {1};

  // Children come before their parents in a valid linkage, so one forward pass suffices.
  std::vector<double> subtree_max(linkage.size());
  for (int k = 0; k + 1 < n; ++k) {
    double largest = statistics[k].coefficient;
    for (const int child : {linkage[k].first, linkage[k].second}) {
      if (child >= n) largest = std::max(largest, subtree_max[child - n]);
    }
    subtree_max[k] = largest;
  }
  return cut_by_monotone_criterion(linkage, subtree_max, cutoff);
}

}  // namespace tava
