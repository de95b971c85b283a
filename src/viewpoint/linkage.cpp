// UPGMA by the nearest-neighbour chain, with SciPy's post-processing (docs/architecture.md).
//
// What is matched, and why the result equals scipy.cluster.hierarchy.linkage(y, 'average')
// even with ties (SciPy 1.10, `_hierarchy.nn_chain` and `label`):
// - The chain is SciPy's: it starts at the lowest-numbered live cluster; from the chain's top
//   x the next link is the live cluster nearest to x, where the previous chain element is the
//   candidate to beat (so a tie with it closes the chain) and otherwise the lowest index wins a
//   tie (strict `<` over indices in ascending order).
// - Clusters live at the index of their higher-numbered member: merging x < y keeps the new
//   cluster at y and drops x.
// - The Lance-Williams update is the same expression, (nx * d(i,x) + ny * d(i,y)) / (nx + ny)
//   in double, so every height is bit for bit SciPy's when the input distances are.
// - Merges are then sorted stably by height (NumPy's mergesort), and renumbered with a
//   union-find: the k-th sorted merge creates n + k, and its row names the two roots found for
//   the recorded indices, smaller id first. (The merges form a tree over the leaves, so the two
//   roots always differ and the result is a valid tree whatever order rounding sorts them in.)
// Ties thus give SciPy's tree, not just a valid one; tests compare bit for bit.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tava/viewpoint/linkage.hpp"

namespace tava {
namespace {

// A merge as the chain finds it: the two cluster indices (positions 0..n-1), smaller first.
struct ChainMerge {
  int first = 0;
  int second = 0;
  double height = 0.0;
};

void check_distances(const std::vector<double>& condensed, int sample_count) {
  if (sample_count < 1) {
    throw std::invalid_argument("average_linkage: needs at least one sample");
  }
  const std::size_t n = static_cast<std::size_t>(sample_count);
  if (condensed.size() != n * (n - 1) / 2) {
    throw std::invalid_argument("average_linkage: " + std::to_string(condensed.size()) +
                                " distances for " + std::to_string(n) +
                                " samples (needs n(n-1)/2)");
  }
  // Bounded so that nx * d(i,x) + ny * d(i,y) cannot overflow.
  const double largest = std::numeric_limits<double>::max() / static_cast<double>(n);
  for (const double distance : condensed) {
    if (!(distance >= 0.0 && distance <= largest)) {
      throw std::invalid_argument(
          "average_linkage: distances must be finite, non-negative and below DBL_MAX / n");
    }
  }
}

struct Neighbour {
  int index = -1;
  double distance = std::numeric_limits<double>::infinity();
};

// The live clusters by index, ascending, and the condensed matrix between them.
class ClusterDistances {
 public:
  ClusterDistances(std::vector<double>&& condensed, int n)
      : distances_(std::move(condensed)), row_base_(n), live_(n) {
    // Pair (i, j), i < j, sits at n*i - i*(i+1)/2 + (j - i - 1) = row_base_[i] + j.
    for (int i = 0; i < n; ++i) {
      const std::ptrdiff_t row = i;
      row_base_[i] = row * n - row * (row + 1) / 2 - row - 1;
    }
    std::iota(live_.begin(), live_.end(), 0);
  }

  const std::vector<int>& live() const { return live_; }
  double& at(int i, int j) {
    return i < j ? distances_[row_base_[i] + j] : distances_[row_base_[j] + i];
  }

  // The live cluster nearest to x other than x, starting from `candidate`: ascending indices,
  // strict `<`, so the candidate given or else the lowest index wins ties.
  // Not inlined: inside chain_merges GCC 12 keeps the running minimum on the stack, a
  // store-to-load round trip per element that costs a third of the linkage's time.
  [[gnu::noinline]] Neighbour nearest(int x, Neighbour candidate) const {
    int index = candidate.index;
    double distance = candidate.distance;  // a value, so it stays in a register
    const auto split = std::lower_bound(live_.begin(), live_.end(), x);
    for (auto i = live_.begin(); i != split; ++i) {  // column x of the rows above x
      const double to_i = distances_[row_base_[*i] + x];
      if (to_i < distance) {
        distance = to_i;
        index = *i;
      }
    }
    const double* row = distances_.data() + row_base_[x];
    for (auto i = split + 1; i < live_.end(); ++i) {  // row x, contiguous
      const double to_i = row[*i];
      if (to_i < distance) {
        distance = to_i;
        index = *i;
      }
    }
    return {index, distance};
  }

  void remove(int x) { live_.erase(std::lower_bound(live_.begin(), live_.end(), x)); }

 private:
  std::vector<double> distances_;
  std::vector<std::ptrdiff_t> row_base_;
  std::vector<int> live_;
};

// The nearest-neighbour chain: merges in the order found (heights not yet sorted).
std::vector<ChainMerge> chain_merges(std::vector<double>&& condensed, int n) {
  ClusterDistances clusters(std::move(condensed), n);
  std::vector<int> sizes(n, 1);
  std::vector<int> chain;
  chain.reserve(n);
  std::vector<ChainMerge> merges;
  merges.reserve(n - 1);
  for (int step = 0; step + 1 < n; ++step) {
    if (chain.empty()) chain.push_back(clusters.live().front());
    int x = 0;
    int y = 0;
    double height = 0.0;
    while (true) {
      x = chain.back();
      const int previous = chain.size() > 1 ? chain[chain.size() - 2] : -1;
      Neighbour candidate;  // none: +infinity, which every live cluster beats
      if (previous >= 0) candidate = {previous, clusters.at(x, previous)};
      const Neighbour found = clusters.nearest(x, candidate);
      y = found.index;
      height = found.distance;
      if (y == previous) break;  // mutual nearest neighbours
      chain.push_back(y);
    }
    chain.resize(chain.size() - 2);
    if (x > y) std::swap(x, y);
    merges.push_back({x, y, height});

    const int size_x = sizes[x];
    const int size_y = sizes[y];
    sizes[x] = 0;
    sizes[y] = size_x + size_y;
    clusters.remove(x);
    const double weight_x = size_x;
    const double weight_y = size_y;
    const double total = size_x + size_y;
    for (const int i : clusters.live()) {
      if (i == y) continue;
      double& to_y = clusters.at(i, y);
      to_y = (weight_x * clusters.at(i, x) + weight_y * to_y) / total;
    }
  }
  return merges;
}

// Union-find over the 2n - 1 tree nodes: each merge's root is the node it created last.
class MergeLabels {
 public:
  explicit MergeLabels(int n) : parent_(2 * n - 1), sizes_(2 * n - 1, 1), next_(n) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  int find(int node) {
    int root = node;
    while (parent_[root] != root) root = parent_[root];
    while (parent_[node] != root) node = std::exchange(parent_[node], root);
    return root;
  }

  // Joins two roots into the next node; returns its size.
  int join(int root_a, int root_b) {
    parent_[root_a] = next_;
    parent_[root_b] = next_;
    sizes_[next_] = sizes_[root_a] + sizes_[root_b];
    return sizes_[next_++];
  }

 private:
  std::vector<int> parent_;
  std::vector<int> sizes_;
  int next_;
};

Linkage label_sorted(std::vector<ChainMerge> merges, int n) {
  std::stable_sort(merges.begin(), merges.end(),
                   [](const ChainMerge& a, const ChainMerge& b) { return a.height < b.height; });
  MergeLabels labels(n);
  Linkage linkage;
  linkage.reserve(merges.size());
  for (const ChainMerge& merge : merges) {
    const int root_a = labels.find(merge.first);
    const int root_b = labels.find(merge.second);
    const int size = labels.join(root_a, root_b);
    linkage.push_back({std::min(root_a, root_b), std::max(root_a, root_b), merge.height, size});
  }
  return linkage;
}

}  // namespace

Linkage average_linkage(std::vector<double>&& condensed, int sample_count) {
  check_distances(condensed, sample_count);
  if (sample_count == 1) return {};
  return label_sorted(chain_merges(std::move(condensed), sample_count), sample_count);
}

Linkage average_linkage(const std::vector<double>& condensed, int sample_count) {
  return average_linkage(std::vector<double>(condensed), sample_count);
}

void check_linkage(const Linkage& linkage) {
  const int n = static_cast<int>(linkage.size()) + 1;
  std::vector<int> sizes(2 * n - 1, 1);
  std::vector<bool> used(2 * n - 1, false);
  for (int k = 0; k + 1 < n; ++k) {
    const Merge& merge = linkage[k];
    const std::string where = "linkage: merge " + std::to_string(k);
    if (merge.first == merge.second) {
      throw std::invalid_argument(where + " joins a cluster with itself");
    }
    for (const int id : {merge.first, merge.second}) {
      if (id < 0 || id >= n + k) {
        throw std::invalid_argument(where + " uses cluster " + std::to_string(id) +
                                    " before it exists");
      }
      if (used[id]) {
        throw std::invalid_argument(where + " uses cluster " + std::to_string(id) + " again");
      }
      used[id] = true;
    }
    if (!(std::isfinite(merge.height) && merge.height >= 0.0)) {
      throw std::invalid_argument(where + ": height must be finite and non-negative");
    }
    sizes[n + k] = sizes[merge.first] + sizes[merge.second];
    if (merge.size != sizes[n + k]) {
      throw std::invalid_argument(where + ": size " + std::to_string(merge.size) + ", expected " +
                                  std::to_string(sizes[n + k]));
    }
  }
}

}  // namespace tava
