#include "tava/viewpoint/study_simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "study_test_support.hpp"
#include "tava/core/angles.hpp"
#include "tava/viewpoint/study.hpp"

namespace tava {
namespace {

using test_support::viewpoints_from;

ViewpointTable shipped_viewpoints() {
  return read_viewpoints(std::string(TAVA_SOURCE_DIR) + "/data/viewpoint-study/viewpoints.csv");
}

TEST(StudySimulation, SameSeedSameBytesOtherSeedOtherBytes) {
  const ViewpointTable viewpoints = shipped_viewpoints();
  const auto text = [&](std::uint64_t seed) {
    return format_trials_csv(simulate_study(viewpoints, paper_latent_field(), 7, seed), viewpoints);
  };
  EXPECT_EQ(text(42), text(42));
  EXPECT_NE(text(42), text(43));
}

TEST(StudySimulation, FollowsTheStudyDesign) {
  const ViewpointTable viewpoints = shipped_viewpoints();
  const std::vector<LatentAffordance> latent = paper_latent_field();
  const TrialTable trials = simulate_study(viewpoints, latent, 12, 5);
  // 12 subjects x 4 affordances x 5 groups.
  ASSERT_EQ(trials.trials.size(), 12U * 4U * 5U);
  std::map<std::string, std::set<std::pair<std::string, std::string>>> seen;  // subject ->
  std::map<std::pair<std::string, std::size_t>, int> per_viewpoint;
  for (const Trial& trial : trials.trials) {
    EXPECT_GT(trial.time_s, 0.0);
    EXPECT_GE(trial.errors, 0);
    // One viewpoint per group and affordance for each subject.
    EXPECT_TRUE(seen[trial.subject]
                    .insert({trial.affordance, viewpoints.viewpoints[trial.viewpoint].group})
                    .second);
    ++per_viewpoint[{trial.affordance, trial.viewpoint}];
  }
  EXPECT_EQ(seen.size(), 12U);
  EXPECT_EQ(seen.begin()->first, "s01");
  // Block randomization: two blocks of six subjects see each viewpoint twice per affordance.
  EXPECT_EQ(per_viewpoint.size(), 4U * 30U);
  for (const auto& [key, count] : per_viewpoint) EXPECT_EQ(count, 2);
  // The written lines number the trials.
  EXPECT_EQ(trials.trials.front().line, 2);
  EXPECT_EQ(trials.trials.back().line, 241);
}

TEST(StudySimulation, PaperLatentFieldHasThePublishedManifolds) {
  const std::vector<LatentAffordance> latent = paper_latent_field();
  ASSERT_EQ(latent.size(), 4U);
  const std::map<std::string, std::vector<double>> published = {
      {"reachability", {-0.49, -0.19, 0.49, 0.6}},
      {"passability", {-0.46, -0.42, -0.38, -0.3, 0.21, 0.46}},
      {"manipulability", {-0.15, -0.04, 0.25, 0.36, 0.49, 2.00}},
      {"traversability", {-0.41, -0.32, -0.31, -0.27, -0.07, 0.01, 0.18, 1.04, 2.6}}};
  const ViewpointTable viewpoints = shipped_viewpoints();
  for (const LatentAffordance& affordance : latent) {
    const std::vector<double>& values = published.at(affordance.affordance);
    ASSERT_EQ(affordance.manifolds.size(), values.size()) << affordance.affordance;
    for (std::size_t m = 0; m < values.size(); ++m) {
      EXPECT_DOUBLE_EQ(affordance.manifolds[m].value, values[m]);
    }
    // On the shipped layout every manifold holds a viewpoint, and its anchors are viewpoints.
    const std::vector<std::size_t> membership = latent_membership(viewpoints, affordance);
    std::vector<int> sizes(values.size(), 0);
    for (const std::size_t m : membership) ++sizes[m];
    std::size_t anchors = 0;
    for (std::size_t m = 0; m < values.size(); ++m) {
      EXPECT_EQ(sizes[m], static_cast<int>(affordance.manifolds[m].anchors.size()))
          << affordance.affordance << " M" << m + 1;
      anchors += affordance.manifolds[m].anchors.size();
    }
    EXPECT_EQ(anchors, 30U) << affordance.affordance;
  }
}

// Three groups of four viewpoints with the same shape (azimuth steps 4, 6, 10 degrees, so
// each merges one viewpoint at a time), far apart and valued apart.
constexpr const char* kThreeRegions =
    "id,group,radius_m,elevation_deg,azimuth_deg\n"
    "f1,front,1.5,30,-10\nf2,front,1.5,30,-6\nf3,front,1.5,30,0\nf4,front,1.5,30,10\n"
    "l1,left,1.5,30,70\nl2,left,1.5,30,74\nl3,left,1.5,30,80\nl4,left,1.5,30,90\n"
    "b1,back,1.5,30,190\nb2,back,1.5,30,194\nb3,back,1.5,30,200\nb4,back,1.5,30,210\n";

LatentManifold region(const ViewpointTable& viewpoints, const std::string& prefix, double value) {
  LatentManifold manifold{prefix, value, {}};
  for (const Viewpoint& viewpoint : viewpoints.viewpoints) {
    if (viewpoint.id.rfind(prefix, 0) == 0) {
      manifold.anchors.push_back({viewpoint.elevation, viewpoint.azimuth});
    }
  }
  return manifold;
}

TEST(StudySimulation, RoundTripRecoversAKnownLatentField) {
  const ViewpointTable viewpoints = viewpoints_from(kThreeRegions);
  const std::vector<LatentAffordance> latent = {
      {"reachability",
       {region(viewpoints, "f", -1.0), region(viewpoints, "l", 0.0), region(viewpoints, "b", 1.2)}},
      {"passability",
       {region(viewpoints, "l", -1.0), region(viewpoints, "b", 0.0),
        region(viewpoints, "f", 1.2)}}};
  // Low noise: little trial noise, no distractions, so many errors that counting is exact
  // to a few per cent.
  StudySimulationConfig config;
  config.trial_noise = 0.01;
  config.distraction_probability = 0.0;
  config.mean_errors = 400.0;
  config.errors_per_unit = 1.0;
  const TrialTable trials = simulate_study(viewpoints, latent, 40, 11, config);
  const StudyResult result = analyze_study(trials, viewpoints);

  ASSERT_EQ(result.affordances.size(), 2U);
  for (std::size_t a = 0; a < 2; ++a) {
    const AffordanceManifolds& recovered = result.affordances[a];
    const LatentAffordance& truth = latent[a];
    ASSERT_EQ(recovered.affordance, truth.affordance);
    ASSERT_EQ(recovered.viewpoints.size(), 12U);
    ASSERT_EQ(recovered.clustering.manifolds.size(), 3U) << truth.affordance;
    // The latent manifolds are listed best first, so rank k + 1 is latent manifold k.
    const std::vector<std::size_t> membership = latent_membership(viewpoints, truth);
    for (std::size_t i = 0; i < 12; ++i) {
      EXPECT_EQ(recovered.clustering.rank_of[i], static_cast<int>(membership[i]) + 1)
          << truth.affordance << " " << viewpoints.viewpoints[i].id;
    }
  }
}

// docs/validation.md: even the exact latent values, without any simulated noise, do not
// cluster into the paper's counts (4, 6, 6, 9) on the regular shipped layout, because equal
// values in a region give sibling merges of exactly equal height (coefficient 2/sqrt(3)).
TEST(StudySimulation, PaperLatentFieldClusteredWithoutNoise) {
  const ViewpointTable viewpoints = shipped_viewpoints();
  const std::map<std::string, std::size_t> expected = {
      {"reachability", 10}, {"passability", 9}, {"manipulability", 6}, {"traversability", 7}};
  for (const LatentAffordance& affordance : paper_latent_field()) {
    std::vector<double> values;
    for (const std::size_t m : latent_membership(viewpoints, affordance)) {
      values.push_back(affordance.manifolds[m].value);
    }
    EXPECT_EQ(cluster_manifolds(viewpoints.viewpoints, values).manifolds.size(),
              expected.at(affordance.affordance))
        << affordance.affordance;
    if (affordance.affordance == "traversability") {
      EXPECT_EQ(cluster_manifolds(viewpoints.viewpoints, values, {1.14, 2}).manifolds.size(), 11U);
    }
  }
}

}  // namespace
}  // namespace tava
