// What the command-line tests share: running the real `tava` binary in a scratch folder and
// reading what it wrote.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tava::cli_test {

namespace fs = std::filesystem;

// The repository's root, where the shipped scenarios and data are.
inline const std::string kSource = TAVA_SOURCE_DIR;
inline const std::string kIndoor = kSource + "/scenarios/indoor-mockup.yaml";

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Each test gets its own scratch folder, named after the suite and the test so that tests
// run in parallel (ctest -j) never share one.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    work_ = fs::temp_directory_path() /
            (std::string("tava_cli_test_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(work_);
    fs::create_directories(work_);
  }
  void TearDown() override { fs::remove_all(work_); }

  // Runs `tava ARGUMENTS` with stdin closed; returns its exit code, stdout and stderr.
  CommandResult tava(const std::string& arguments) const {
    const fs::path out = work_ / "stdout.txt";
    const fs::path err = work_ / "stderr.txt";
    const std::string command = std::string(TAVA_CLI_PATH) + " " + arguments + " >" + out.string() +
                                " 2>" + err.string() + " </dev/null";
    const int status = std::system(command.c_str());
    CommandResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    result.out = read_file(out);
    result.err = read_file(err);
    return result;
  }

  // Writes `text` to `name` in the scratch folder and returns its path.
  fs::path write(const std::string& name, const std::string& text) const {
    fs::path path = work_ / name;
    std::ofstream(path) << text;
    return path;
  }

  fs::path work_;
};

// A 4 x 3 m room at 0.2 m with a pillar the tether may wrap, the UGV before it and the shipped
// viewpoint study, so planning takes milliseconds. `objects` are more entries of map.objects,
// `tasks` the entries of tasks (YAML list items, each line starting with "  - " or "    - ").
inline std::string pillar_room(const std::string& name, const std::string& objects,
                               const std::string& tasks) {
  const std::string study = std::string(TAVA_SOURCE_DIR) + "/data/viewpoint-study";
  return "name: " + name +
         "\n"
         "map:\n"
         "  bounds: {min: [0, 0, -0.2], max: [4, 3, 2.4]}\n"
         "  resolution: 0.2\n"
         "  objects:\n"
         "    - {name: floor, ground: {height: 0.0}}\n"
         "    - {name: pillar, box: {center: [2.0, 1.5, 1.2], size: [0.4, 0.4, 2.4]},\n"
         "       tether_contact: true}\n" +
         objects +
         "ugv:\n"
         "  position: [0.6, 1.5, 0.0]\n"
         "  reel_offset: [0.0, 0.0, 0.2]\n"
         "uav: {radius: 0.2, max_tether_length: 8.0}\n" +
         (tasks.empty() ? std::string() : "tasks:\n" + tasks) +
         "viewpoint_study:\n  viewpoints: " + study + "/viewpoints.csv\n  trials: " + study +
         "/trials.csv\n";
}

}  // namespace tava::cli_test
