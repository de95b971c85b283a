// `tava cluster`'s contract, run as a user would: output keys, column choice, exit codes.
// (Agreement with SciPy on random data is scripts/check_cluster.py, ctest
// cli_cluster_matches_scipy.)
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.hpp"

namespace tava::cli_test {
namespace {

using ClusterCli = CliTest;

// 10, 4, 1, 0 on a line with a label column and a fixed radius (zero spread).
constexpr const char* kLine = "name,x,radius\nfar,10,1.5\nmid,4,1.5\nnear,1,1.5\nzero,0,1.5\n";

TEST_F(ClusterCli, WritesTheLinkageInconsistencyAndLabels) {
  const fs::path samples = write("line.csv", kLine);
  const fs::path out = work_ / "line.json";
  const CommandResult result =
      tava("cluster --samples " + samples.string() + " --cutoff 0.5 --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(read_file(out));
  EXPECT_EQ(json["columns"], nlohmann::json({"x", "radius"}));
  EXPECT_EQ(json["samples"], 4);
  EXPECT_EQ(json["metric"], "seuclidean");
  EXPECT_EQ(json["depth"], 2);
  EXPECT_DOUBLE_EQ(json["cutoff"].get<double>(), 0.5);
  ASSERT_EQ(json["linkage"].size(), 3u);
  EXPECT_EQ(json["linkage"][0][0], 2);
  EXPECT_EQ(json["linkage"][0][1], 3);
  EXPECT_EQ(json["linkage"][2][3], 4);
  ASSERT_EQ(json["inconsistency"].size(), 3u);
  EXPECT_EQ(json["inconsistency"][0][2], 1);
  EXPECT_EQ(json["labels"], nlohmann::json({3, 2, 1, 1}));  // SciPy's numbering
  EXPECT_EQ(json["cluster_count"], 3);
  EXPECT_EQ(json["variances"][1], 0.0);
  for (const char* key : {"distances", "linkage", "inconsistency", "flat_clusters"}) {
    EXPECT_TRUE(json["timings_ms"].contains(key)) << key;
  }
  EXPECT_NE(result.err.find("name"), std::string::npos) << "names the column left out";
}

TEST_F(ClusterCli, NamedColumnsAndStdout) {
  const fs::path samples = write("line.csv", kLine);
  const CommandResult result =
      tava("-q cluster --samples " + samples.string() + " --columns x --metric euclidean");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["columns"], nlohmann::json({"x"}));
  EXPECT_EQ(json["metric"], "euclidean");
  EXPECT_DOUBLE_EQ(json["linkage"][2][2].get<double>(), 25.0 / 3.0);
}

TEST_F(ClusterCli, BadInputExitsThreeNamingFileLineAndColumn) {
  struct Case {
    const char* name;
    const char* text;
    const char* extra;
    const char* message;
  };
  const Case cases[] = {
      {"empty.csv", "", "", "empty.csv:"},
      {"header.csv", "x,y\n", "", "0 sample(s)"},
      {"one.csv", "x,y\n1,2\n", "", "one.csv:2: 1 sample(s)"},
      {"nan.csv", "x,y\n1,2\n3,nan\n", "", "nan.csv:3: column 'y'"},
      {"text.csv", "x,y\na,b\nc,d\n", "", "no numeric column"},
      {"missing.csv", "x,y\n1,2\n3,4\n", "--columns x,z", "column 'z'"},
      {"word.csv", "x,y\n1,2\n3,four\n", "--columns x,y", "word.csv:3: column 'y'"},
  };
  for (const Case& c : cases) {
    const fs::path samples = write(c.name, c.text);
    const CommandResult result = tava("cluster --samples " + samples.string() + " " + c.extra);
    EXPECT_EQ(result.exit_code, 3) << c.name << ": " << result.err;
    EXPECT_NE(result.err.find(c.message), std::string::npos) << c.name << ": " << result.err;
  }
  EXPECT_EQ(tava("cluster --samples " + (work_ / "absent.csv").string()).exit_code, 3);
}

TEST_F(ClusterCli, UsageErrorsExitTwo) {
  const std::string samples = write("line.csv", kLine).string();
  for (const std::string extra :
       {"--depth 0", "--metric cityblock", "--cutoff nan", "--columns x,x", "--cutoff"}) {
    EXPECT_EQ(tava("cluster --samples " + samples + " " + extra).exit_code, 2) << extra;
  }
  EXPECT_EQ(tava("cluster").exit_code, 2);
}

}  // namespace
}  // namespace tava::cli_test
