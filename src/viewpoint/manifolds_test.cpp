#include "tava/viewpoint/manifolds.hpp"

#include <gtest/gtest.h>

#include <set>

#include "study_test_support.hpp"
#include "tava/core/angles.hpp"

namespace tava {
namespace {

TEST(Manifolds, RankedByAscendingMeanValue) {
  // Label 2 holds values 0.5 and 0.1 (mean 0.3), label 1 holds -1, label 3 holds 0.2.
  const std::vector<Manifold> manifolds = rank_manifolds({2, 1, 2, 3}, {0.5, -1.0, 0.1, 0.2});
  ASSERT_EQ(manifolds.size(), 3U);
  EXPECT_EQ(manifolds[0].rank, 1);
  EXPECT_DOUBLE_EQ(manifolds[0].value, -1.0);
  EXPECT_EQ(manifolds[0].members, (std::vector<std::size_t>{1}));
  EXPECT_EQ(manifolds[1].rank, 2);
  EXPECT_DOUBLE_EQ(manifolds[1].value, 0.2);
  EXPECT_EQ(manifolds[2].rank, 3);
  EXPECT_DOUBLE_EQ(manifolds[2].value, 0.3);
  EXPECT_EQ(manifolds[2].members, (std::vector<std::size_t>{0, 2}));
  // Equal values rank by their first member, whatever their labels.
  const std::vector<Manifold> tied = rank_manifolds({2, 1}, {0.5, 0.5});
  EXPECT_EQ(tied[0].members, (std::vector<std::size_t>{0}));
  EXPECT_THROW(rank_manifolds({1}, {0.0, 1.0}), std::invalid_argument);
}

TEST(Manifolds, SamplesAreRadiusAnglesAndValueAsGiven) {
  const ViewpointTable table = test_support::viewpoints_from(
      "id,group,radius_m,elevation_deg,azimuth_deg\na,front,1.5,30,-10\nb,back,2,60,350\n");
  const Eigen::MatrixXd samples = manifold_samples(table.viewpoints, {0.25, -0.5});
  ASSERT_EQ(samples.rows(), 2);
  ASSERT_EQ(samples.cols(), 4);
  EXPECT_DOUBLE_EQ(samples(0, 0), 1.5);
  EXPECT_DOUBLE_EQ(samples(0, 1), deg_to_rad(30.0));
  EXPECT_DOUBLE_EQ(samples(0, 2), deg_to_rad(-10.0));
  EXPECT_DOUBLE_EQ(samples(1, 2), deg_to_rad(350.0));  // not -10: angles are not wrapped
  EXPECT_DOUBLE_EQ(samples(1, 3), -0.5);
}

TEST(Manifolds, ClusteringIsConsistentAndUnitFree) {
  // Two far apart triples of viewpoints with different values and the same shape, so the top
  // merge joins two children of equal height: its inconsistency is 2/sqrt(3) = 1.1547, the
  // most three links allow, above the cutoff 1.15, and the triples stay apart.
  const ViewpointTable table = test_support::viewpoints_from(
      "id,group,radius_m,elevation_deg,azimuth_deg\n"
      "a,front,1.5,10,0\nb,front,1.5,12,5\nc,front,1.5,15,12\n"
      "d,back,1.5,60,170\ne,back,1.5,62,175\nf,back,1.5,65,182\n");
  const std::vector<double> values = {-0.5, -0.45, -0.4, 0.8, 0.85, 0.9};
  const ManifoldClustering clustering = cluster_manifolds(table.viewpoints, values);
  ASSERT_EQ(clustering.linkage.size(), 5U);
  ASSERT_EQ(clustering.inconsistency.size(), 5U);
  ASSERT_EQ(clustering.labels.size(), 6U);
  std::set<std::size_t> covered;
  for (const Manifold& manifold : clustering.manifolds) {
    for (const std::size_t member : manifold.members) {
      EXPECT_EQ(clustering.rank_of[member], manifold.rank);
      EXPECT_TRUE(covered.insert(member).second);
    }
  }
  EXPECT_EQ(covered.size(), 6U);
  // The triples never share a manifold, and the best manifold is in the first.
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 3; j < 6; ++j) EXPECT_NE(clustering.rank_of[i], clustering.rank_of[j]);
  }
  EXPECT_EQ(clustering.rank_of[0], 1);

  // Degrees or radians, metres or centimetres: the standardized distance gives the same tree.
  std::vector<Viewpoint> scaled = table.viewpoints;
  for (Viewpoint& viewpoint : scaled) {
    viewpoint.radius *= 100.0;
    viewpoint.elevation = rad_to_deg(viewpoint.elevation);
    viewpoint.azimuth = rad_to_deg(viewpoint.azimuth);
  }
  const ManifoldClustering same = cluster_manifolds(scaled, values);
  for (std::size_t k = 0; k < same.linkage.size(); ++k) {
    EXPECT_EQ(same.linkage[k].first, clustering.linkage[k].first);
    EXPECT_EQ(same.linkage[k].second, clustering.linkage[k].second);
    EXPECT_NEAR(same.linkage[k].height, clustering.linkage[k].height, 1e-9);
  }
  EXPECT_EQ(same.labels, clustering.labels);
  EXPECT_THROW(cluster_manifolds({table.viewpoints[0]}, {0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace tava
