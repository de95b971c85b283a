#include "tava/viewpoint/performance.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "study_test_support.hpp"

namespace tava {
namespace {

using test_support::input_error_of;
using test_support::kFiveViewpoints;
using test_support::trials_from;
using test_support::viewpoints_from;

TEST(PerformanceScores, MatchHandComputedExample) {
  // Subject a: times 10, 20, 30 -> mean 20, sample sd sqrt((100 + 0 + 100) / 2) = 10, so
  //   z(t) = -1, 0, 1; errors 0, 1, 5 -> mean 2, sd sqrt((4 + 1 + 9) / 2) = sqrt(7), so
  //   z(e) = -2/sqrt(7), -1/sqrt(7), 3/sqrt(7) = -0.7559289, -0.3779645, 1.1338934;
  //   P = 0.4 z(t) + 0.6 z(e) = -0.8535574, -0.2267787, 1.0803361.
  // Subject b: times 5, 7 -> mean 6, sd sqrt(2); errors 2, 0 -> mean 1, sd sqrt(2);
  //   P = 0.4 (-1/sqrt(2)) + 0.6 (1/sqrt(2)) = 0.1414214 and its negative.
  // The subjects' rows interleave: scoring groups by subject, not by position.
  const ViewpointTable viewpoints = viewpoints_from(kFiveViewpoints);
  const TrialTable trials = trials_from(
      "subject,affordance,viewpoint,time_s,errors\n"
      "a,reachability,f,10,0\n"
      "b,reachability,f,5,2\n"
      "a,passability,l,20,1\n"
      "b,passability,t,7,0\n"
      "a,reachability,t,30,5\n",
      viewpoints);
  const std::vector<double> scores = performance_scores(trials);
  ASSERT_EQ(scores.size(), 5U);
  EXPECT_NEAR(scores[0], -0.8535574, 1e-7);
  EXPECT_NEAR(scores[1], 0.1414214, 1e-7);
  EXPECT_NEAR(scores[2], -0.2267787, 1e-7);
  EXPECT_NEAR(scores[3], -0.1414214, 1e-7);
  EXPECT_NEAR(scores[4], 1.0803361, 1e-7);
  // Other weights: time only gives the time z-scores.
  const std::vector<double> time_only = performance_scores(trials, {1.0, 0.0});
  EXPECT_NEAR(time_only[0], -1.0, 1e-12);
  EXPECT_NEAR(time_only[4], 1.0, 1e-12);
}

TEST(PerformanceScores, RefusesSubjectsWithoutSpread) {
  const ViewpointTable viewpoints = viewpoints_from(kFiveViewpoints);
  const auto error = [&](const std::string& rows) {
    return input_error_of([&] {
      performance_scores(
          trials_from("subject,affordance,viewpoint,time_s,errors\n" + rows, viewpoints));
    });
  };
  EXPECT_EQ(error("a,reachability,f,10,0\na,reachability,l,20,1\nb,reachability,f,9,2\n"),
            "trials.csv:4: subject 'b' has only one trial; scores standardize by each "
            "subject's sample standard deviation, which needs two");
  EXPECT_EQ(error("a,reachability,f,10,0\na,reachability,l,10,1\n"),
            "trials.csv:2: subject 'a': all 2 times are equal (10), so they cannot be "
            "standardized; exclude the subject");
  EXPECT_EQ(error("a,reachability,f,10,0\nc,reachability,f,3,1\nc,reachability,l,4,1\n"
                  "a,reachability,l,12,1\n"),
            "trials.csv:3: subject 'c': all 2 error counts are equal (1), so they cannot be "
            "standardized; exclude the subject");
}

}  // namespace
}  // namespace tava
