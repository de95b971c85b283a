// The command line's contract, exercised as a user would: exit codes, output keys, files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.hpp"
#include "tava/io/npy.hpp"

namespace {

namespace fs = std::filesystem;
using tava::cli_test::CliTest;
using tava::cli_test::CommandResult;
using tava::cli_test::read_file;

// A 2 x 1 x 1 m room at 0.1 m with one 0.4 m cube of crates; a task and the UGV in free space.
constexpr const char* kSmallScenario = R"(name: small-room
map:
  bounds: {min: [0, 0, 0], max: [2, 1, 1]}
  resolution: 0.1
  visibility: {rays: 16, max_range: 3.0}
  objects:
    - {name: crates, box: {center: [1.0, 0.5, 0.2], size: [0.4, 0.4, 0.4]}, colour: "#aa5500"}
ugv:
  position: [0.3, 0.5, 0.0]
  yaw_deg: 0
  reel_offset: [0.0, 0.0, 0.45]
tasks:
  - {name: look, affordance: reachability, point: [1.6, 0.5, 0.3], heading_deg: 180}
)";

TEST_F(CliTest, UsageErrorsExitTwo) {
  EXPECT_EQ(tava("").exit_code, 2);
  EXPECT_EQ(tava("bogus").exit_code, 2);
  EXPECT_EQ(tava("map info").exit_code, 2);  // --scenario is required
  const fs::path scenario = write("small.yaml", kSmallScenario);
  EXPECT_EQ(
      tava("map export --scenario " + scenario.string() + " --field bogus --out x.npy").exit_code,
      2);
  EXPECT_EQ(tava("map render --scenario " + scenario.string() + " --field distance --out a.svg")
                .exit_code,
            2);  // a slice needs --z
  const CommandResult off_map = tava("map render --scenario " + scenario.string() +
                                     " --field distance --z 7 --out " + (work_ / "a.svg").string());
  EXPECT_EQ(off_map.exit_code, 2);
  EXPECT_NE(off_map.err.find("outside the map"), std::string::npos) << off_map.err;
  EXPECT_EQ(tava("--help").exit_code, 0);
}

TEST_F(CliTest, MapInfoReportsTheMap) {
  const fs::path scenario = write("small.yaml", kSmallScenario);
  const CommandResult result = tava("map info --scenario " + scenario.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json info = nlohmann::json::parse(result.out);
  EXPECT_EQ(info["scenario"], "small-room");
  EXPECT_EQ(info["dims"], nlohmann::json({20, 10, 10}));
  EXPECT_EQ(info["voxels"], 2000);
  EXPECT_EQ(info["occupied_voxels"], 64);  // the 4 x 4 x 4 voxels of the crates
  EXPECT_DOUBLE_EQ(info["occupied_fraction"].get<double>(), 64.0 / 2000.0);
  EXPECT_EQ(info["objects"][0]["name"], "crates");
  EXPECT_EQ(info["objects"][0]["colour"], "#aa5500");
  EXPECT_EQ(info["objects"][0]["voxels"], 64);
  EXPECT_EQ(info["tasks"][0]["name"], "look");
  // The task's voxel centre (x = 1.65) is 0.5 m from the nearest crate voxel centre (1.15).
  EXPECT_NEAR(info["tasks"][0]["distance_to_obstacle_m"].get<double>(), 0.5, 1e-6);
  for (const char* key : {"load_scenario", "build_map", "distance_field", "visibility_field"}) {
    EXPECT_TRUE(info["timings_ms"].contains(key)) << key;
  }
  EXPECT_NE(result.err.find("small-room"), std::string::npos);  // the human summary
}

TEST_F(CliTest, MapInfoWritesToOut) {
  const fs::path scenario = write("small.yaml", kSmallScenario);
  const fs::path out = work_ / "info.json";
  ASSERT_EQ(tava("map info --scenario " + scenario.string() + " --out " + out.string()).exit_code,
            0);
  EXPECT_EQ(nlohmann::json::parse(read_file(out))["voxels"], 2000);
}

TEST_F(CliTest, BadScenarioFilesExitThreeWithFileAndLine) {
  const CommandResult missing = tava("map info --scenario " + (work_ / "nope.yaml").string());
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_NE(missing.err.find("nope.yaml"), std::string::npos) << missing.err;

  std::string bad = kSmallScenario;
  bad.replace(bad.find("resolution: 0.1"), 15, "resolution: -2");
  const fs::path scenario = write("bad.yaml", bad);
  const CommandResult result = tava("map info --scenario " + scenario.string());
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_NE(result.err.find(scenario.string() + ":4:"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("resolution"), std::string::npos) << result.err;

  const fs::path empty = write("empty.yaml", "");
  EXPECT_EQ(tava("map info --scenario " + empty.string()).exit_code, 3);
}

TEST_F(CliTest, ExportWritesNpyAndSidecar) {
  const fs::path scenario = write("small.yaml", kSmallScenario);
  const fs::path npy = work_ / "distance.npy";
  const CommandResult result = tava("map export --scenario " + scenario.string() +
                                    " --field distance --out " + npy.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const tava::NpyArray array = tava::read_npy(npy.string());
  EXPECT_EQ(array.dtype, "<f4");
  EXPECT_EQ(array.shape, (std::vector<std::size_t>{20, 10, 10}));
  const nlohmann::json sidecar = nlohmann::json::parse(read_file(work_ / "distance.json"));
  EXPECT_EQ(sidecar["shape"], nlohmann::json({20, 10, 10}));
  EXPECT_DOUBLE_EQ(sidecar["resolution"].get<double>(), 0.1);
  EXPECT_EQ(sidecar["origin"], nlohmann::json({0.0, 0.0, 0.0}));
  // Brute force over the crates' voxel centres, x in [0.85, 1.15], y in [0.35, 0.65], z in
  // [0.05, 0.35]: exact for every voxel.
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 10; ++j) {
      for (int k = 0; k < 10; ++k) {
        const double x = 0.05 + 0.1 * i;
        const double y = 0.05 + 0.1 * j;
        const double z = 0.05 + 0.1 * k;
        const double dx = std::max({0.85 - x, 0.0, x - 1.15});
        const double dy = std::max({0.35 - y, 0.0, y - 0.65});
        const double dz = std::max({0.05 - z, 0.0, z - 0.35});
        const float value = array.floats[(static_cast<std::size_t>(i) * 10 + j) * 10 + k];
        EXPECT_NEAR(value, std::sqrt(dx * dx + dy * dy + dz * dz), 1e-5)
            << i << "," << j << "," << k;
      }
    }
  }
  const fs::path occupancy = work_ / "occupancy.npy";
  ASSERT_EQ(tava("map export --scenario " + scenario.string() + " --field occupancy --out " +
                 occupancy.string())
                .exit_code,
            0);
  const tava::NpyArray occupied = tava::read_npy(occupancy.string());
  EXPECT_EQ(occupied.dtype, "|u1");
  EXPECT_EQ(std::count(occupied.bytes.begin(), occupied.bytes.end(), 1), 64);
}

TEST_F(CliTest, RenderDrawsAnSvg) {
  const fs::path scenario = write("small.yaml", kSmallScenario);
  const fs::path svg = work_ / "map.svg";
  ASSERT_EQ(tava("map render --scenario " + scenario.string() + " --out " + svg.string()).exit_code,
            0);
  const std::string picture = read_file(svg);
  EXPECT_EQ(picture.rfind("<svg", 0), 0U);
  EXPECT_NE(picture.find(">crates<"), std::string::npos);
  EXPECT_NE(picture.find(">look<"), std::string::npos);
  const fs::path slice = work_ / "visibility.svg";
  ASSERT_EQ(tava("map render --scenario " + scenario.string() +
                 " --field visibility --z 0.5 --out " + slice.string())
                .exit_code,
            0);
  EXPECT_NE(read_file(slice).find("mean isovist length"), std::string::npos);
}

TEST_F(CliTest, ShippedScenariosLoad) {
  for (const char* name : {"indoor-mockup", "disaster-city-prop133", "staircase", "iros-column"}) {
    const std::string path = std::string(TAVA_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
    const fs::path svg = work_ / (std::string(name) + ".svg");
    const CommandResult result = tava("map render --scenario " + path + " --out " + svg.string());
    EXPECT_EQ(result.exit_code, 0) << name << ": " << result.err;
  }
}

}  // namespace
