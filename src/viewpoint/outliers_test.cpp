#include "tava/viewpoint/outliers.hpp"

#include <gtest/gtest.h>

#include "study_test_support.hpp"

namespace tava {
namespace {

using test_support::kFiveViewpoints;
using test_support::trials_from;
using test_support::viewpoints_from;

TEST(Outliers, MedianAndScaledMad) {
  EXPECT_DOUBLE_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_DOUBLE_EQ(median({7.0}), 7.0);
  EXPECT_THROW(median({}), std::invalid_argument);
  // 10, 11, 12, 13, 40: median 12, deviations 2, 1, 0, 1, 28, their median 1.
  EXPECT_DOUBLE_EQ(scaled_median_absolute_deviation({10, 11, 12, 13, 40}, 1.4826), 1.4826);
}

TEST(Outliers, RejectsTimesBeyondThreeScaledMadsOfTheirGroup) {
  const ViewpointTable viewpoints = viewpoints_from(kFiveViewpoints);
  const TrialTable trials = trials_from(
      "subject,affordance,viewpoint,time_s,errors\n"
      // (reachability, f): 10, 11, 12, 13, 40. Median 12, scaled MAD 1.4826, limit
      // 3 x 1.4826 = 4.4478: 40 is 28 away (out), 10 is 2 away (in).
      "a,reachability,f,10,0\nb,reachability,f,11,0\nc,reachability,f,12,0\n"
      "d,reachability,f,13,0\ne,reachability,f,40,0\n"
      // (passability, f): 5, 5, 5, 6. MAD 0 (three of four equal): as MATLAB's isoutlier,
      // every time that differs from the median at all is out, so 6 is.
      "a,passability,f,5,0\nb,passability,f,5,0\nc,passability,f,5,0\nd,passability,f,6,0\n"
      // (reachability, l): 1 and 100. Two times are never outliers: each is one MAD away.
      "a,reachability,l,1,0\nb,reachability,l,100,0\n"
      // (reachability, t): one trial, never an outlier.
      "a,reachability,t,1000,0\n",
      viewpoints);
  const std::vector<OutlierRejection> rejected = time_outliers(trials);
  ASSERT_EQ(rejected.size(), 2U);
  EXPECT_EQ(rejected[0].trial, 4U);
  EXPECT_DOUBLE_EQ(rejected[0].median_s, 12.0);
  EXPECT_DOUBLE_EQ(rejected[0].scaled_mad_s, 1.4826);
  EXPECT_EQ(rejected[1].trial, 8U);
  EXPECT_DOUBLE_EQ(rejected[1].median_s, 5.0);
  EXPECT_DOUBLE_EQ(rejected[1].scaled_mad_s, 0.0);
  // A looser threshold keeps 40 (28 <= 20 x 1.4826 = 29.652).
  EXPECT_EQ(time_outliers(trials, {20.0, 1.4826}).size(), 1U);
}

}  // namespace
}  // namespace tava
