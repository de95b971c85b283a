// Viewpoint manifolds: viewpoints clustered by where they lie and what they are worth, then
// ranked (paper, "Viewpoints Clustering").
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "tava/viewpoint/linkage.hpp"
#include "tava/viewpoint/study_data.hpp"

namespace tava {

struct ClusteringConfig {
  double cutoff = 1.15;  // inconsistency coefficient at or below which merges form one manifold
  int depth = 2;         // levels of links below a merge that its inconsistency compares with
};

// The clustering samples s_i = (r_i, θ_i, φ_i, |v_i|), one row per viewpoint: radius,
// elevation and azimuth as the file gives them (radians here: the standardized distance
// divides each dimension by its spread, so degrees or radians give the same distances).
Eigen::MatrixXd manifold_samples(const std::vector<Viewpoint>& viewpoints,
                                 const std::vector<double>& values);

// A ranked manifold. Members index the viewpoints that were clustered, in their order.
struct Manifold {
  int rank = 0;        // 1 = best = lowest value
  double value = 0.0;  // mean |v| of the members
  std::vector<std::size_t> members;
};

// Ranks the flat clusters `labels` (one per viewpoint, any label values) by ascending mean
// value; equal values rank by their first member. Returns the manifolds by rank.
std::vector<Manifold> rank_manifolds(const std::vector<int>& labels,
                                     const std::vector<double>& values);

struct ManifoldClustering {
  Linkage linkage;                           // UPGMA over the standardized distances
  std::vector<Inconsistency> inconsistency;  // one row per merge, at the configured depth
  std::vector<int> labels;                   // SciPy fcluster labels, one per viewpoint
  std::vector<int> rank_of;                  // the manifold rank of each viewpoint
  std::vector<Manifold> manifolds;           // by rank
};

// Standardized Euclidean distances of the samples, average linkage, flat clusters by the
// inconsistency coefficient, ranked. Needs at least two viewpoints (one is one manifold).
ManifoldClustering cluster_manifolds(const std::vector<Viewpoint>& viewpoints,
                                     const std::vector<double>& values,
                                     const ClusteringConfig& config = {});

}  // namespace tava
