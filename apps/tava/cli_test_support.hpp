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

}  // namespace tava::cli_test
