#include "tava/viewpoint/study_data.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "study_test_support.hpp"
#include "tava/core/angles.hpp"

namespace tava {
namespace {

using test_support::input_error_of;
using test_support::kFiveViewpoints;
using test_support::trials_from;
using test_support::viewpoints_from;

constexpr const char* kTrialsHeader = "subject,affordance,viewpoint,time_s,errors\n";

TEST(StudyData, ReadsViewpointsInRadiansAsGiven) {
  const ViewpointTable table = viewpoints_from(
      "# a layout\nid,group,radius_m,elevation_deg,azimuth_deg,note\n"
      "v1,front,1.5,11.5,-30,x\n"
      "v2,back,1.5,36.87,210,y\n");
  ASSERT_EQ(table.viewpoints.size(), 2U);
  const Viewpoint& back = table.viewpoints[1];
  EXPECT_EQ(back.id, "v2");
  EXPECT_EQ(back.group, "back");
  EXPECT_DOUBLE_EQ(back.radius, 1.5);
  EXPECT_DOUBLE_EQ(back.elevation, deg_to_rad(36.87));
  EXPECT_DOUBLE_EQ(back.azimuth, deg_to_rad(210.0));  // not wrapped to -150
  EXPECT_EQ(back.line, 4);
  EXPECT_EQ(table.find("v1"), 0U);
  EXPECT_EQ(table.find("v3"), std::nullopt);
}

TEST(StudyData, BadViewpointsNameFileLineAndColumn) {
  const auto error = [](const std::string& rows) {
    return input_error_of(
        [&] { viewpoints_from("id,group,radius_m,elevation_deg,azimuth_deg\n" + rows); });
  };
  EXPECT_EQ(input_error_of([] { viewpoints_from("id,group,radius_m,elevation_deg\nv,top,1,2\n"); }),
            "viewpoints.csv:1: missing column 'azimuth_deg'; the header has: id, group, "
            "radius_m, elevation_deg");
  EXPECT_EQ(input_error_of([] { viewpoints_from(""); }),
            "viewpoints.csv:1: empty file: no header row");
  EXPECT_EQ(error(""), "viewpoints.csv:1: no viewpoints: the file has a header but no rows");
  EXPECT_EQ(error("v1,top,1.5,80,0\nv1,front,1.5,10,0\n"),
            "viewpoints.csv:3: column 'id': duplicate viewpoint id 'v1' (first on line 2)");
  EXPECT_EQ(error(",top,1.5,80,0\n"), "viewpoints.csv:2: column 'id': must not be empty");
  EXPECT_EQ(error("v1,up,1.5,80,0\n"),
            "viewpoints.csv:2: column 'group': unknown group 'up'; the groups are front, left, "
            "back, right, top");
  EXPECT_EQ(error("v1,top,0,80,0\n"),
            "viewpoints.csv:2: column 'radius_m': must be positive, got 0");
  EXPECT_EQ(error("v1,top,nan,80,0\n"),
            "viewpoints.csv:2: column 'radius_m': not a finite number: 'nan'");
  EXPECT_EQ(error("v1,top,1.5,91,0\n"),
            "viewpoints.csv:2: column 'elevation_deg': must lie in [-90, 90], got 91");
  EXPECT_EQ(error("v1,top,1.5,80,400\n"),
            "viewpoints.csv:2: column 'azimuth_deg': must lie in [-360, 360], got 400");
  EXPECT_EQ(error("v1,top,1.5,80\n"), "viewpoints.csv:2: row has 4 fields, the header has 5");
}

TEST(StudyData, ReadsTrials) {
  const ViewpointTable viewpoints = viewpoints_from(kFiveViewpoints);
  const TrialTable table = trials_from(std::string(kTrialsHeader) +
                                           "s1,reachability,l,12.5,0\n"
                                           "s1,reachability,t,7,3\n",
                                       viewpoints);
  ASSERT_EQ(table.trials.size(), 2U);
  EXPECT_EQ(table.source, "trials.csv");
  const Trial& trial = table.trials[1];
  EXPECT_EQ(trial.subject, "s1");
  EXPECT_EQ(trial.affordance, "reachability");
  EXPECT_EQ(trial.viewpoint, 4U);
  EXPECT_DOUBLE_EQ(trial.time_s, 7.0);
  EXPECT_EQ(trial.errors, 3);
  EXPECT_EQ(trial.line, 3);
}

TEST(StudyData, BadTrialsNameFileLineAndColumn) {
  const ViewpointTable viewpoints = viewpoints_from(kFiveViewpoints);
  const auto error = [&](const std::string& rows) {
    return input_error_of([&] { trials_from(kTrialsHeader + rows, viewpoints); });
  };
  EXPECT_EQ(
      input_error_of([&] { trials_from("subject,affordance,viewpoint,errors\n", viewpoints); }),
      "trials.csv:1: missing column 'time_s'; the header has: subject, affordance, "
      "viewpoint, errors");
  EXPECT_EQ(input_error_of([&] { trials_from("", viewpoints); }),
            "trials.csv:1: empty file: no header row");
  EXPECT_EQ(error(""), "trials.csv:1: no trials: the file has a header but no rows");
  EXPECT_EQ(error("s1,reachability,f,10,0\ns1,reachability,v99,10,0\n"),
            "trials.csv:3: column 'viewpoint': unknown viewpoint 'v99': not in viewpoints.csv");
  EXPECT_EQ(error("s1,reachability,f,nan,0\n"),
            "trials.csv:2: column 'time_s': not a finite number: 'nan'");
  EXPECT_EQ(error("s1,reachability,f,abc,0\n"),
            "trials.csv:2: column 'time_s': not a number: 'abc'");
  EXPECT_EQ(error("s1,reachability,f,-3,0\n"),
            "trials.csv:2: column 'time_s': must be a positive time, got -3");
  EXPECT_EQ(error("s1,reachability,f,0,0\n"),
            "trials.csv:2: column 'time_s': must be a positive time, got 0");
  EXPECT_EQ(error("s1,reachability,f,10,-1\n"),
            "trials.csv:2: column 'errors': must be a whole number >= 0, got -1");
  EXPECT_EQ(error("s1,reachability,f,10,1.5\n"),
            "trials.csv:2: column 'errors': not an integer: '1.5'");
  EXPECT_EQ(error("s1,reachability,f,10,nan\n"),
            "trials.csv:2: column 'errors': not an integer: 'nan'");
  EXPECT_EQ(error(",reachability,f,10,0\n"), "trials.csv:2: column 'subject': must not be empty");
  EXPECT_EQ(error("s1,,f,10,0\n"), "trials.csv:2: column 'affordance': must not be empty");
  EXPECT_EQ(error("s1,reachability,f,10,0\ns2,reachability,f,10,0\ns1,reachability,f,11,1\n"),
            "trials.csv:4: subject 's1' already has a trial of 'reachability' from viewpoint 'f' "
            "(line 2)");
}

TEST(StudyData, TrialsRoundTripThroughCsv) {
  const ViewpointTable viewpoints = viewpoints_from(kFiveViewpoints);
  const std::string text = std::string(kTrialsHeader) +
                           "s1,reachability,f,12.50,0\n"
                           "\"s, 2\",passability,t,7.25,3\n";
  const TrialTable table = trials_from(text, viewpoints);
  EXPECT_EQ(format_trials_csv(table, viewpoints), text);
}

}  // namespace
}  // namespace tava
