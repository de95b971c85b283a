#include "tava/io/path_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "tava/core/error.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

// The message of the InputError that parsing `text` raises, or "" when it parses.
std::string path_file_error(const std::string& text) {
  try {
    parse_path(text, "p.txt");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(PathFile, ReadsWaypointsWithTheirLines) {
  const PathFile path = parse_path(
      "# a path\n"
      "\n"
      "0.8 1.65 1.0\n"
      "  1\t2   3  # a trailing comment\r\n"
      "   # an indented comment\n"
      "-1.5e-1 +2 0\n",
      "p.txt");
  ASSERT_EQ(path.waypoints.size(), 3U);
  EXPECT_EQ(path.waypoints[0], Vec3(0.8, 1.65, 1.0));
  EXPECT_EQ(path.waypoints[1], Vec3(1.0, 2.0, 3.0));
  EXPECT_EQ(path.waypoints[2], Vec3(-0.15, 2.0, 0.0));
  EXPECT_EQ(path.lines, (std::vector<int>{3, 4, 6}));
}

TEST(PathFile, DropsAByteOrderMarkAndNeedsNoFinalLineBreak) {
  const PathFile path = parse_path(
      "\xEF\xBB\xBF"
      "1 2 3\n4 5 6",
      "p.txt");
  ASSERT_EQ(path.waypoints.size(), 2U);
  EXPECT_EQ(path.waypoints[1], Vec3(4.0, 5.0, 6.0));
}

TEST(PathFile, RoundTripsEveryDouble) {
  Rng rng = make_rng(7);
  std::uniform_real_distribution<double> coordinate(-100.0, 100.0);
  std::vector<Vec3> written(50);
  std::ostringstream text;
  text.precision(17);
  text << "# random\n";
  for (Vec3& waypoint : written) {
    waypoint = Vec3(coordinate(rng), coordinate(rng), coordinate(rng));
    text << waypoint.x() << ' ' << waypoint.y() << '\t' << waypoint.z() << '\n';
  }
  EXPECT_EQ(parse_path(text.str(), "p.txt").waypoints, written);
}

TEST(PathFile, RefusesWhatIsNotThreeFiniteNumbers) {
  EXPECT_TRUE(contains(path_file_error("1 2 3\n1 2 abc\n"), "p.txt:2: z: not a number: 'abc'"));
  EXPECT_TRUE(contains(path_file_error("1 2 3\nnan 2 3\n"), "p.txt:2: x: not a finite number"));
  EXPECT_TRUE(contains(path_file_error("1 2 3\n1 -inf 3\n"), "p.txt:2: y: not a finite number"));
  EXPECT_TRUE(contains(path_file_error("1 2 3\n1 2 1e999\n"), "p.txt:2: z: not a number"));
  EXPECT_TRUE(contains(path_file_error("1,2,3\n4 5 6\n"), "p.txt:1: a waypoint is three numbers"));
  EXPECT_TRUE(contains(path_file_error("1 2 3\n4 5\n"), "p.txt:2:"));
  EXPECT_TRUE(
      contains(path_file_error("1 2 3\n4 5 6 0.01 0.01 0.01\n"), "has 6 values (a path file"));
  const std::string with_nul("1 2 3\n1 2 3\0\n", 13);
  EXPECT_TRUE(contains(path_file_error(with_nul), "p.txt:2: NUL byte"));
}

TEST(PathFile, NeedsAWaypointAndTakesOne) {
  EXPECT_TRUE(contains(path_file_error(""), "p.txt: no waypoints"));
  EXPECT_TRUE(contains(path_file_error("# only\n\n  \n"), "p.txt: no waypoints"));
  // One waypoint is a path: the UAV flies there from the reel and holds.
  const PathFile single = parse_path("# hold here\n\n1 2 3 # the view\n", "p.txt");
  ASSERT_EQ(single.waypoints.size(), 1U);
  EXPECT_EQ(single.waypoints[0], Vec3(1.0, 2.0, 3.0));
  EXPECT_EQ(single.lines, (std::vector<int>{3}));
}

TEST(PathFile, FormattedPathsReadBackExactly) {
  Rng rng = make_rng(11);
  std::uniform_real_distribution<double> coordinate(-100.0, 100.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  std::vector<Vec3> written;
  for (int n = 0; n < 200; ++n) {
    written.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
  }
  // Values whose shortest form needs an exponent, a sign or no digits after the point.
  for (int n = 0; n < 50; ++n) {
    written.emplace_back(std::ldexp(coordinate(rng), exponent(rng)), -0.0, 1e21);
  }
  written.emplace_back(0.1 + 0.2, 5e-324, -1.7976931348623157e308);
  const std::string text = format_path(written, {"from a test", "", "two\nlines # with a mark"});
  EXPECT_TRUE(text.starts_with("# from a test\n#\n# two\n# lines # with a mark\n"))
      << text.substr(0, 200);
  const PathFile read = parse_path(text, "p.txt");
  ASSERT_EQ(read.waypoints.size(), written.size());
  for (std::size_t n = 0; n < written.size(); ++n) {
    for (int axis = 0; axis < 3; ++axis) {
      // Bit for bit: the sign of -0 too.
      EXPECT_EQ(std::signbit(read.waypoints[n][axis]), std::signbit(written[n][axis])) << n;
      EXPECT_EQ(read.waypoints[n][axis], written[n][axis]) << n;
    }
  }
  EXPECT_EQ(read.lines.front(), 5);
  // One waypoint, no comment.
  EXPECT_EQ(parse_path(format_path({Vec3(3.35, 1.95, 1.05)}), "p.txt").waypoints,
            (std::vector<Vec3>{Vec3(3.35, 1.95, 1.05)}));
  EXPECT_EQ(format_path({Vec3(3.35, 1.95, 1.05)}), "3.35 1.95 1.05\n");
}

TEST(PathFile, EveryPrefixParsesOrFailsCleanly) {
  const std::string text = "# header\n0.8 1.65 1.0\n1.0 0.8 1.1 # c\n\n2.5 0.8 1.2\n";
  for (std::size_t size = 0; size <= text.size(); ++size) {
    try {
      const PathFile path = parse_path(text.substr(0, size), "p.txt");
      EXPECT_GE(path.waypoints.size(), 1U);
      EXPECT_EQ(path.lines.size(), path.waypoints.size());
    } catch (const InputError&) {
    }
  }
}

TEST(PathFile, ReadsFilesAndNamesMissingOnes) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "tava_path_file_test.txt";
  std::ofstream(file) << "0 0 1\n1 0 1\n";
  EXPECT_EQ(read_path(file.string()).waypoints.size(), 2U);
  std::filesystem::remove(file);
  try {
    read_path(file.string());
    FAIL() << "a missing file was read";
  } catch (const InputError& error) {
    EXPECT_TRUE(contains(error.what(), "tava_path_file_test.txt: cannot open"));
  }
}

}  // namespace
}  // namespace tava
