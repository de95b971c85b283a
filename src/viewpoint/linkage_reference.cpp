#include "viewpoint/linkage_reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace tava::reference {
namespace {

// The leaves under each tree node (0 .. 2n-2).
std::vector<std::vector<int>> leaves_of_nodes(const Linkage& linkage) {
  const int n = static_cast<int>(linkage.size()) + 1;
  std::vector<std::vector<int>> leaves(2 * n - 1);
  for (int leaf = 0; leaf < n; ++leaf) leaves[leaf] = {leaf};
  for (int k = 0; k + 1 < n; ++k) {
    leaves[n + k] = leaves[linkage[k].first];
    leaves[n + k].insert(leaves[n + k].end(), leaves[linkage[k].second].begin(),
                         leaves[linkage[k].second].end());
  }
  return leaves;
}

// The heights of `merge` and of the merges up to `levels_below` levels under it.
void collect_heights(const Linkage& linkage, int merge, int levels_below,
                     std::vector<double>& heights) {
  const int n = static_cast<int>(linkage.size()) + 1;
  heights.push_back(linkage[merge].height);
  if (levels_below == 0) return;
  for (const int child : {linkage[merge].first, linkage[merge].second}) {
    if (child >= n) collect_heights(linkage, child - n, levels_below - 1, heights);
  }
}

// Whether `merge` and every merge below it have coefficient <= cutoff.
bool holds_together(const Linkage& linkage, const std::vector<Inconsistency>& statistics, int merge,
                    double cutoff) {
  const int n = static_cast<int>(linkage.size()) + 1;
  if (!(statistics[merge].coefficient <= cutoff)) return false;
  for (const int child : {linkage[merge].first, linkage[merge].second}) {
    if (child >= n && !holds_together(linkage, statistics, child - n, cutoff)) return false;
  }
  return true;
}

}  // namespace

Linkage average_linkage(const std::vector<double>& condensed, int sample_count) {
  const int n = sample_count;
  std::vector<std::vector<double>> leaf_distance(n, std::vector<double>(n, 0.0));
  std::size_t index = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      leaf_distance[i][j] = leaf_distance[j][i] = condensed.at(index++);
    }
  }
  struct Cluster {
    int id = 0;
    std::vector<int> leaves;
  };
  std::vector<Cluster> clusters;
  for (int leaf = 0; leaf < n; ++leaf) clusters.push_back({leaf, {leaf}});

  Linkage linkage;
  for (int k = 0; k + 1 < n; ++k) {
    std::size_t best_a = 0;
    std::size_t best_b = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < clusters.size(); ++a) {
      for (std::size_t b = a + 1; b < clusters.size(); ++b) {
        double sum = 0.0;
        for (const int u : clusters[a].leaves) {
          for (const int v : clusters[b].leaves) sum += leaf_distance[u][v];
        }
        const double mean =
            sum / static_cast<double>(clusters[a].leaves.size() * clusters[b].leaves.size());
        if (mean < best) {
          best = mean;
          best_a = a;
          best_b = b;
        }
      }
    }
    Cluster merged{n + k, clusters[best_a].leaves};
    merged.leaves.insert(merged.leaves.end(), clusters[best_b].leaves.begin(),
                         clusters[best_b].leaves.end());
    const int id_a = clusters[best_a].id;
    const int id_b = clusters[best_b].id;
    linkage.push_back(
        {std::min(id_a, id_b), std::max(id_a, id_b), best, static_cast<int>(merged.leaves.size())});
    // Ids only grow, so appending keeps the clusters in id order.
    clusters.erase(clusters.begin() + static_cast<std::ptrdiff_t>(best_b));
    clusters.erase(clusters.begin() + static_cast<std::ptrdiff_t>(best_a));
    clusters.push_back(std::move(merged));
  }
  return linkage;
}

std::vector<Inconsistency> inconsistency(const Linkage& linkage, int depth) {
  std::vector<Inconsistency> result;
  for (int k = 0; k < static_cast<int>(linkage.size()); ++k) {
    std::vector<double> heights;
    collect_heights(linkage, k, depth - 1, heights);
    const double count = static_cast<double>(heights.size());
    double sum = 0.0;
    for (const double height : heights) sum += height;
    const double mean = sum / count;
    double squares = 0.0;
    for (const double height : heights) squares += (height - mean) * (height - mean);
    Inconsistency row;
    row.mean = mean;
    row.count = static_cast<int>(heights.size());
    row.std = heights.size() < 2 ? 0.0 : std::sqrt(squares / (count - 1.0));
    row.coefficient = row.std > 0.0 ? (linkage[k].height - mean) / row.std : 0.0;
    result.push_back(row);
  }
  return result;
}

std::vector<int> flat_clusters_by_inconsistency(const Linkage& linkage, double cutoff, int depth) {
  const int n = static_cast<int>(linkage.size()) + 1;
  const std::vector<Inconsistency> statistics = reference::inconsistency(linkage, depth);
  const std::vector<std::vector<int>> leaves = leaves_of_nodes(linkage);
  // Every leaf starts alone; a merge that holds together claims all its leaves. Merges come
  // after the merges below them, so the highest merge that holds together claims last.
  std::vector<int> owner(n);
  for (int leaf = 0; leaf < n; ++leaf) owner[leaf] = leaf;
  for (int k = 0; k + 1 < n; ++k) {
    if (!holds_together(linkage, statistics, k, cutoff)) continue;
    for (const int leaf : leaves[n + k]) owner[leaf] = n + k;
  }
  return canonical_labels(owner);
}

std::vector<int> canonical_labels(const std::vector<int>& labels) {
  std::map<int, int> renumbered;
  std::vector<int> result;
  for (const int label : labels) {
    const int next = static_cast<int>(renumbered.size()) + 1;
    result.push_back(renumbered.try_emplace(label, next).first->second);
  }
  return result;
}

}  // namespace tava::reference
