// Replays tests/data/fuzz-regressions/<target>/*: inputs that once crashed, hung or nearly
// exhausted memory. Each must now parse or be refused with an InputError, quickly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tava/core/error.hpp"
#include "tava/map/octomap_import.hpp"
#include "tava/map/point_cloud.hpp"

namespace tava {
namespace {

struct RegressionInput {
  std::string name;
  std::string bytes;
};

std::vector<RegressionInput> regression_inputs(const std::string& target) {
  const std::filesystem::path folder =
      std::filesystem::path(TAVA_SOURCE_DIR) / "tests/data/fuzz-regressions" / target;
  std::vector<RegressionInput> inputs;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    std::ifstream file(entry.path(), std::ios::binary);
    inputs.push_back(
        {entry.path().filename().string(), std::string(std::istreambuf_iterator<char>(file), {})});
  }
  return inputs;
}

// Parses every input of the target's folder with `parse`, which may throw only InputError.
template <typename Parse>
void replay(const std::string& target, Parse parse) {
  const std::vector<RegressionInput> inputs = regression_inputs(target);
  EXPECT_FALSE(inputs.empty()) << "no regression inputs for " << target;
  for (const RegressionInput& input : inputs) {
    SCOPED_TRACE(target + "/" + input.name);
    try {
      parse(input.bytes);
    } catch (const InputError&) {
    }
  }
}

TEST(PointCloudFuzzRegressions, PcdInputsParseOrFail) {
  replay("pcd_fuzz", [](const std::string& bytes) { parse_point_cloud(bytes, "pcd", "in.pcd"); });
}

TEST(PointCloudFuzzRegressions, PlyInputsParseOrFail) {
  replay("ply_fuzz", [](const std::string& bytes) { parse_point_cloud(bytes, "ply", "in.ply"); });
}

TEST(OctomapFuzzRegressions, InputsParseOrFail) {
  // As in fuzz/octomap_fuzz.cpp: the first byte picks the encoding (odd: .ot, even: .bt).
  replay("octomap_fuzz", [](const std::string& bytes) {
    if (!bytes.empty()) {
      const std::string format = (static_cast<unsigned char>(bytes[0]) & 1U) != 0 ? "ot" : "bt";
      parse_octomap(bytes.substr(1), format, "in." + format);
    }
  });
}

}  // namespace
}  // namespace tava
