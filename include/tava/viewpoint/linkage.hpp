// Agglomerative hierarchical clustering with average linkage (UPGMA), the inconsistency
// coefficient and flat clusters, in the SciPy/MATLAB conventions (docs/architecture.md, `tava
// cluster`). A general tool: any number of samples and dimensions, ties and duplicate points
// included.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace tava {

enum class DistanceMetric {
  kEuclidean,
  // Each dimension divided by its sample standard deviation (n - 1); a dimension with zero
  // spread contributes nothing (MATLAB's and SciPy's seuclidean would divide by zero).
  kStandardizedEuclidean,
};

// Condensed pairwise distances of the rows of `samples`, in SciPy's pdist order: the distance
// of rows i < j is at index n*i - i*(i+1)/2 + (j - i - 1). One row gives none. Throws
// std::invalid_argument on no rows, non-finite samples, or a distance beyond double's range.
std::vector<double> pairwise_distances(const Eigen::MatrixXd& samples, DistanceMetric metric);

// The sample variance (n - 1) of each column, as NumPy's var(axis=0, ddof=1) computes it, bit
// for bit (its summation order); exactly 0 for a column whose values are all equal and for a
// single row. kStandardizedEuclidean divides by these; a zero one leaves its column out.
Eigen::VectorXd column_variances(const Eigen::MatrixXd& samples);

// One merge of the tree. Leaves are 0 .. n-1; the k-th merge (0-based) creates cluster n + k.
struct Merge {
  int first = 0;  // the smaller cluster id of the pair, as SciPy orders them
  int second = 0;
  double height = 0.0;  // the average-linkage distance between the two clusters
  int size = 0;         // leaves under the new cluster
};
using Linkage = std::vector<Merge>;

// UPGMA over condensed distances of n samples (n >= 1; n - 1 merges), O(n^2) time by the
// nearest-neighbour chain. Merges are sorted by height, as scipy.cluster.hierarchy.linkage
// (method='average') returns them, with equal heights in the order SciPy gives them.
// Throws std::invalid_argument unless sample_count >= 1, the size is n(n-1)/2 and every
// distance is finite, non-negative and at most DBL_MAX / n (so averages cannot overflow).
Linkage average_linkage(const std::vector<double>& condensed, int sample_count);
// The same, working in the given matrix's storage instead of a copy (it is consumed).
Linkage average_linkage(std::vector<double>&& condensed, int sample_count);

// Throws std::invalid_argument unless `linkage` is a tree over n = size + 1 leaves: merge k
// joins two distinct ids below n + k not used before, with a finite height >= 0 and the sum
// of their sizes.
void check_linkage(const Linkage& linkage);

// One row per merge, as scipy.cluster.hierarchy.inconsistent(Z, depth): the mean and standard
// deviation (n - 1; 0 for one link) of the heights of the links up to `depth` levels below
// and including the merge, their count, and the coefficient (height - mean) / std (0 when
// std is 0).
struct Inconsistency {
  double mean = 0.0;
  double std = 0.0;
  int count = 0;
  double coefficient = 0.0;
};
// Throws std::invalid_argument on an invalid linkage (check_linkage) or depth < 1.
std::vector<Inconsistency> inconsistency(const Linkage& linkage, int depth = 2);

// Flat clusters as scipy.cluster.hierarchy.fcluster(Z, cutoff, criterion='inconsistent',
// depth): a merge and all merges below it whose coefficients are all <= cutoff form one
// cluster. Labels are 1 .. k, numbered in SciPy's order; one label per sample. Throws
// std::invalid_argument as inconsistency() does, and on a NaN cutoff.
std::vector<int> flat_clusters_by_inconsistency(const Linkage& linkage, double cutoff,
                                                int depth = 2);

}  // namespace tava
