#include "tava/viewpoint/study.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "study_test_support.hpp"

namespace tava {
namespace {

using test_support::input_error_of;
using test_support::kFiveViewpoints;
using test_support::trials_from;
using test_support::viewpoints_from;

// Subjects a, b, c do reachability from f, l and t; x (to be excluded) alone saw b.
// (reachability, f) has times 10, 10.5, 30 (and x's 999): median 10.5, deviations 0.5, 0 and
// 19.5, scaled MAD 1.4826 x 0.5 = 0.7413, so c's 30 s is an outlier once x is out.
constexpr const char* kTrials =
    "subject,affordance,viewpoint,time_s,errors\n"
    "a,reachability,f,10,0\n"
    "a,reachability,l,20,2\n"
    "a,reachability,t,15,1\n"
    "b,reachability,f,10.5,1\n"
    "b,reachability,l,25,3\n"
    "b,reachability,t,12,0\n"
    "c,reachability,f,30,1\n"
    "c,reachability,l,18,2\n"
    "c,reachability,t,14,0\n"
    "x,reachability,f,999,9\n"
    "x,reachability,b,5,0\n";

TEST(Study, ScoresRejectsAveragesAndClusters) {
  const ViewpointTable viewpoints = viewpoints_from(kFiveViewpoints);
  const TrialTable trials = trials_from(kTrials, viewpoints);
  StudyConfig config;
  config.excluded_subjects = {"x"};
  const StudyResult result = analyze_study(trials, viewpoints, config);

  EXPECT_EQ(result.subjects_used, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(result.scores.size(), 11U);
  EXPECT_TRUE(std::isnan(result.scores[9]));
  EXPECT_TRUE(std::isnan(result.scores[10]));
  // The kept subjects' scores are those of the table without x.
  TrialTable kept = trials;
  kept.trials.resize(9);
  const std::vector<double> expected = performance_scores(kept);
  for (std::size_t k = 0; k < 9; ++k) EXPECT_DOUBLE_EQ(result.scores[k], expected[k]) << k;

  ASSERT_EQ(result.outliers.size(), 1U);
  EXPECT_EQ(result.outliers[0].trial, 6U);
  EXPECT_DOUBLE_EQ(result.outliers[0].median_s, 10.5);
  EXPECT_DOUBLE_EQ(result.outliers[0].scaled_mad_s, 0.7413);

  ASSERT_EQ(result.affordances.size(), 1U);
  const AffordanceManifolds& reach = result.affordances[0];
  EXPECT_EQ(reach.affordance, "reachability");
  EXPECT_DOUBLE_EQ(reach.cutoff, 1.15);
  EXPECT_EQ(reach.viewpoints, (std::vector<std::size_t>{0, 1, 4}));  // f, l, t
  EXPECT_EQ(reach.unobserved, (std::vector<std::size_t>{2, 3}));     // b (only x), r
  EXPECT_EQ(reach.trial_counts, (std::vector<int>{2, 3, 3}));
  // |v| is the mean P of the remaining subjects: c's rejected trial is not in f's value.
  EXPECT_DOUBLE_EQ(reach.values[0], (expected[0] + expected[3]) / 2.0);
  EXPECT_DOUBLE_EQ(reach.values[1], (expected[1] + expected[4] + expected[7]) / 3.0);
  EXPECT_DOUBLE_EQ(reach.values[2], (expected[2] + expected[5] + expected[8]) / 3.0);
  EXPECT_EQ(reach.clustering.linkage.size(), 2U);
  EXPECT_EQ(reach.clustering.rank_of.size(), 3U);
}

TEST(Study, PerAffordanceCutoff) {
  const ViewpointTable viewpoints = viewpoints_from(kFiveViewpoints);
  const TrialTable trials = trials_from(kTrials, viewpoints);
  StudyConfig config;
  config.excluded_subjects = {"x"};
  config.cutoff_by_affordance["reachability"] = 0.5;
  EXPECT_DOUBLE_EQ(analyze_study(trials, viewpoints, config).affordances[0].cutoff, 0.5);
  config.cutoff_by_affordance["reachabilty"] = 0.5;
  EXPECT_EQ(input_error_of([&] { analyze_study(trials, viewpoints, config); }),
            "trials.csv: a cutoff is given for affordance 'reachabilty', which has no trials");
}

TEST(Study, BadStudiesNameFileAndLine) {
  const ViewpointTable viewpoints = viewpoints_from(kFiveViewpoints);
  const TrialTable trials = trials_from(kTrials, viewpoints);
  StudyConfig config;
  config.excluded_subjects = {"zz"};
  EXPECT_EQ(input_error_of([&] { analyze_study(trials, viewpoints, config); }),
            "trials.csv: excluded subject 'zz' has no trials");
  config.excluded_subjects = {"a", "b", "c", "x"};
  EXPECT_EQ(input_error_of([&] { analyze_study(trials, viewpoints, config); }),
            "trials.csv: every subject is excluded; nothing is left to analyze");

  // Passability seen from two viewpoints only.
  const TrialTable two = trials_from(std::string(kTrials) +
                                         "a,passability,f,11,1\n"
                                         "b,passability,l,13,0\n",
                                     viewpoints);
  config.excluded_subjects = {"x"};
  EXPECT_EQ(input_error_of([&] { analyze_study(two, viewpoints, config); }),
            "trials.csv:13: column 'affordance': 'passability' has trials from only 2 "
            "viewpoints; clustering it needs at least 3");

  // A subject with one trial, caught by the scoring.
  const TrialTable single =
      trials_from(std::string(kTrials) + "y,reachability,r,9,1\n", viewpoints);
  EXPECT_EQ(input_error_of([&] { analyze_study(single, viewpoints, config); }),
            "trials.csv:13: subject 'y' has only one trial; scores standardize by each "
            "subject's sample standard deviation, which needs two");
}

}  // namespace
}  // namespace tava
