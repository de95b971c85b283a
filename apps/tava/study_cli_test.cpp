// `tava study simulate` and `tava study analyze`, run as a user would, and the shipped study
// data kept reproducible: the README's commands must rebuild them exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using tava::cli_test::CliTest;
using tava::cli_test::CommandResult;
using tava::cli_test::read_file;

const std::string kStudyDir = std::string(TAVA_SOURCE_DIR) + "/data/viewpoint-study/";
const std::string kViewpoints = kStudyDir + "viewpoints.csv";
// As data/viewpoint-study/README.md gives them.
const std::string kShippedSimulation = "--subjects 48 --seed 2";
const std::string kShippedAnalysis = "--affordance-cutoff traversability=1.14";

// Equal JSON, numbers to a relative 1e-9 (a build with other optimizations may round the last
// bits of a sum differently).
void expect_json_near(const nlohmann::json& actual, const nlohmann::json& expected,
                      const std::string& where) {
  if (expected.is_number() && actual.is_number()) {
    const double a = actual.get<double>();
    const double e = expected.get<double>();
    EXPECT_NEAR(a, e, 1e-9 * std::max(1.0, std::abs(e))) << where;
    return;
  }
  ASSERT_EQ(actual.type(), expected.type()) << where;
  if (expected.is_object()) {
    ASSERT_EQ(actual.size(), expected.size()) << where;
    for (const auto& [key, value] : expected.items()) {
      ASSERT_TRUE(actual.contains(key)) << where << "." << key;
      expect_json_near(actual[key], value, where + "." + key);
    }
  } else if (expected.is_array()) {
    ASSERT_EQ(actual.size(), expected.size()) << where;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      expect_json_near(actual[k], expected[k], where + "[" + std::to_string(k) + "]");
    }
  } else {
    EXPECT_EQ(actual, expected) << where;
  }
}

class StudyCliTest : public CliTest {
 protected:
  // A small simulated study in the scratch folder.
  fs::path simulate(int subjects, int seed) const {
    const fs::path trials = work_ / ("trials-" + std::to_string(seed) + ".csv");
    const CommandResult result = tava("study simulate --viewpoints " + kViewpoints +
                                      " --subjects " + std::to_string(subjects) + " --seed " +
                                      std::to_string(seed) + " --out " + trials.string());
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return trials;
  }
};

TEST_F(StudyCliTest, SimulateIsDeterministic) {
  const std::string first = read_file(simulate(6, 9));
  EXPECT_EQ(first.rfind("subject,affordance,viewpoint,time_s,errors\n", 0), 0U);
  EXPECT_EQ(std::count(first.begin(), first.end(), '\n'), 1 + 6 * 20);
  const fs::path again = work_ / "again.csv";
  ASSERT_EQ(tava("study simulate --viewpoints " + kViewpoints + " --subjects 6 --seed 9 --out " +
                 again.string())
                .exit_code,
            0);
  EXPECT_EQ(read_file(again), first);
  EXPECT_NE(read_file(simulate(6, 10)), first);
  // Without --out the trials go to stdout.
  const CommandResult to_stdout =
      tava("study simulate --viewpoints " + kViewpoints + " --subjects 6 --seed 9");
  ASSERT_EQ(to_stdout.exit_code, 0);
  EXPECT_EQ(to_stdout.out, first);
}

TEST_F(StudyCliTest, ShippedTrialsAreReproducible) {
  const fs::path trials = work_ / "trials.csv";
  const CommandResult result = tava("study simulate --viewpoints " + kViewpoints + " " +
                                    kShippedSimulation + " --out " + trials.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(read_file(trials) == read_file(kStudyDir + "trials.csv"))
      << "data/viewpoint-study/trials.csv is not what its README's command makes";
}

TEST_F(StudyCliTest, ShippedManifoldsAreCurrent) {
  const fs::path out = work_ / "manifolds.json";
  const fs::path figure = work_ / "manifolds.svg";
  const CommandResult result =
      tava("study analyze --trials " + kStudyDir + "trials.csv --viewpoints " + kViewpoints + " " +
           kShippedAnalysis + " --out " + out.string() + " --figure " + figure.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json fresh = nlohmann::json::parse(read_file(out));
  const nlohmann::json shipped = nlohmann::json::parse(read_file(kStudyDir + "manifolds.json"));
  for (const char* key : {"affordances", "outliers", "subjects_used", "config", "trials"}) {
    expect_json_near(fresh[key], shipped[key], key);
  }
  const std::string picture = read_file(figure);
  EXPECT_EQ(picture.rfind("<svg", 0), 0U);
  for (const char* text : {">reachability", ">passability", ">manipulability", ">traversability",
                           ">M1(", "front (heading)", "lower is better"}) {
    EXPECT_NE(picture.find(text), std::string::npos) << text;
  }
}

TEST_F(StudyCliTest, AnalyzeReportsManifoldsPerAffordance) {
  const fs::path trials = simulate(12, 3);
  const CommandResult result = tava("study analyze --trials " + trials.string() + " --viewpoints " +
                                    kViewpoints + " --exclude s01,s02");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["subjects_used"].size(), 10U);
  EXPECT_EQ(json["subjects_used"][0], "s03");
  EXPECT_EQ(json["config"]["excluded_subjects"], nlohmann::json({"s01", "s02"}));
  EXPECT_DOUBLE_EQ(json["config"]["cutoff"].get<double>(), 1.15);
  EXPECT_EQ(json["config"]["depth"], 2);
  EXPECT_EQ(json["trials"], 240);
  EXPECT_EQ(json["trials_scored"], 200);
  for (const auto& outlier : json["outliers"]) {
    for (const char* key :
         {"subject", "affordance", "viewpoint", "time_s", "median_s", "scaled_mad_s", "line"}) {
      EXPECT_TRUE(outlier.contains(key)) << key;
    }
  }
  ASSERT_EQ(json["affordances"].size(), 4U);
  for (const auto& [name, affordance] : json["affordances"].items()) {
    const auto& viewpoints = affordance["viewpoints"];
    const auto& manifolds = affordance["manifolds"];
    EXPECT_EQ(viewpoints.size() + affordance["unobserved_viewpoints"].size(), 30U) << name;
    EXPECT_EQ(affordance["linkage"].size(), viewpoints.size() - 1) << name;
    EXPECT_EQ(affordance["linkage"][0].size(), 4U) << name;
    // Ranks run 1.. by ascending value, and every viewpoint's manifold lists it.
    for (std::size_t k = 0; k < manifolds.size(); ++k) {
      EXPECT_EQ(manifolds[k]["rank"], k + 1) << name;
      if (k > 0) {
        EXPECT_LE(manifolds[k - 1]["value"].get<double>(), manifolds[k]["value"].get<double>());
      }
    }
    for (const auto& viewpoint : viewpoints) {
      const auto& members = manifolds[viewpoint["manifold"].get<int>() - 1]["viewpoints"];
      EXPECT_NE(std::find(members.begin(), members.end(), viewpoint["id"]), members.end());
    }
  }
}

TEST_F(StudyCliTest, BadStudyFilesExitThreeNamingFileLineAndColumn) {
  const fs::path trials = write("trials.csv",
                                "subject,affordance,viewpoint,time_s,errors\n"
                                "s1,reachability,v01,10,0\n"
                                "s1,reachability,v99,12,1\n");
  const CommandResult unknown =
      tava("study analyze --trials " + trials.string() + " --viewpoints " + kViewpoints);
  EXPECT_EQ(unknown.exit_code, 3);
  EXPECT_NE(unknown.err.find(trials.string() + ":3: column 'viewpoint': unknown viewpoint 'v99'"),
            std::string::npos)
      << unknown.err;

  const fs::path no_time = write("no_time.csv", "subject,affordance,viewpoint,errors\n");
  const CommandResult missing =
      tava("study analyze --trials " + no_time.string() + " --viewpoints " + kViewpoints);
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_NE(missing.err.find(no_time.string() + ":1: missing column 'time_s'"), std::string::npos)
      << missing.err;

  const fs::path simulated = simulate(6, 1);
  const CommandResult excluded = tava("study analyze --trials " + simulated.string() +
                                      " --viewpoints " + kViewpoints + " --exclude nobody");
  EXPECT_EQ(excluded.exit_code, 3);
  EXPECT_NE(excluded.err.find("excluded subject 'nobody' has no trials"), std::string::npos);

  const fs::path bad_viewpoints =
      write("viewpoints.csv", "id,group,radius_m,elevation_deg,azimuth_deg\nv1,up,1.5,10,0\n");
  const CommandResult group =
      tava("study simulate --viewpoints " + bad_viewpoints.string() + " --subjects 2 --seed 1");
  EXPECT_EQ(group.exit_code, 3);
  EXPECT_NE(group.err.find(bad_viewpoints.string() + ":2: column 'group'"), std::string::npos)
      << group.err;
}

TEST_F(StudyCliTest, UsageErrorsExitTwo) {
  EXPECT_EQ(tava("study").exit_code, 2);
  EXPECT_EQ(tava("study analyze --viewpoints " + kViewpoints).exit_code, 2);  // no --trials
  EXPECT_EQ(tava("study simulate --viewpoints " + kViewpoints + " --seed 1").exit_code, 2);
  EXPECT_EQ(tava("study simulate --viewpoints " + kViewpoints + " --subjects 0 --seed 1").exit_code,
            2);
  const fs::path trials = simulate(6, 1);
  const std::string analyze =
      "study analyze --trials " + trials.string() + " --viewpoints " + kViewpoints;
  EXPECT_EQ(tava(analyze + " --cutoff -1").exit_code, 2);
  EXPECT_EQ(tava(analyze + " --depth 0").exit_code, 2);
  const CommandResult bad_cutoff = tava(analyze + " --affordance-cutoff traversability");
  EXPECT_EQ(bad_cutoff.exit_code, 2);
  EXPECT_NE(bad_cutoff.err.find("NAME=CUTOFF"), std::string::npos) << bad_cutoff.err;
}

}  // namespace
