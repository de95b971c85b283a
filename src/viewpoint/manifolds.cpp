#include "tava/viewpoint/manifolds.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace tava {

Eigen::MatrixXd manifold_samples(const std::vector<Viewpoint>& viewpoints,
                                 const std::vector<double>& values) {
  if (viewpoints.size() != values.size()) {
    throw std::invalid_argument("manifold_samples: one value per viewpoint");
  }
  Eigen::MatrixXd samples(static_cast<Eigen::Index>(viewpoints.size()), 4);
  for (std::size_t i = 0; i < viewpoints.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    samples.row(row) << viewpoints[i].radius, viewpoints[i].elevation, viewpoints[i].azimuth,
        values[i];
  }
  return samples;
}

std::vector<Manifold> rank_manifolds(const std::vector<int>& labels,
                                     const std::vector<double>& values) {
  if (labels.size() != values.size()) {
    throw std::invalid_argument("rank_manifolds: one label per value");
  }
  std::map<int, Manifold> by_label;
  for (std::size_t i = 0; i < labels.size(); ++i) by_label[labels[i]].members.push_back(i);
  std::vector<Manifold> manifolds;
  for (auto& [label, manifold] : by_label) {
    double sum = 0.0;
    for (const std::size_t member : manifold.members) sum += values[member];
    manifold.value = sum / static_cast<double>(manifold.members.size());
    manifolds.push_back(std::move(manifold));
  }
  std::sort(manifolds.begin(), manifolds.end(), [](const Manifold& a, const Manifold& b) {
    return a.value != b.value ? a.value < b.value : a.members.front() < b.members.front();
  });
  for (std::size_t k = 0; k < manifolds.size(); ++k) manifolds[k].rank = static_cast<int>(k) + 1;
  return manifolds;
}

ManifoldClustering cluster_manifolds(const std::vector<Viewpoint>& viewpoints,
                                     const std::vector<double>& values,
                                     const ClusteringConfig& config) {
  if (viewpoints.size() < 2) {
    throw std::invalid_argument("cluster_manifolds: needs at least two viewpoints");
  }
  const Eigen::MatrixXd samples = manifold_samples(viewpoints, values);
  ManifoldClustering result;
  result.linkage =
      average_linkage(pairwise_distances(samples, DistanceMetric::kStandardizedEuclidean),
                      static_cast<int>(samples.rows()));
  result.inconsistency = inconsistency(result.linkage, config.depth);
  result.labels = flat_clusters_by_inconsistency(result.linkage, config.cutoff, config.depth);
  result.manifolds = rank_manifolds(result.labels, values);
  result.rank_of.assign(viewpoints.size(), 0);
  for (const Manifold& manifold : result.manifolds) {
    for (const std::size_t member : manifold.members) result.rank_of[member] = manifold.rank;
  }
  return result;
}

}  // namespace tava
