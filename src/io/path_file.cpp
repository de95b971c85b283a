#include "tava/io/path_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string_view>

#include "tava/core/error.hpp"
#include "tava/io/file_bytes.hpp"
#include "tava/io/line_reader.hpp"
#include "tava/io/number_text.hpp"

namespace tava {
namespace {

constexpr char kCommentMarker = '#';
constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
constexpr std::size_t kValuesPerWaypoint = 3;  // x y z
constexpr const char* kAxisNames[kValuesPerWaypoint] = {"x", "y", "z"};

// The line without its comment: a '#' starts one anywhere on a line.
std::string_view without_comment(std::string_view text) {
  return text.substr(0, text.find(kCommentMarker));
}

}  // namespace

PathFile parse_path(const std::string& text, const std::string& source) {
  std::string_view bytes = text;
  if (bytes.substr(0, kByteOrderMark.size()) == kByteOrderMark) {
    bytes.remove_prefix(kByteOrderMark.size());
  }
  LineReader reader(bytes, source);
  PathFile path;
  std::vector<std::string_view> words;
  while (const std::optional<TextLine> line = reader.next_content(kCommentMarker)) {
    split_words(without_comment(line->text), words);
    if (words.empty()) continue;  // a line holding only a trailing comment
    if (words.size() != kValuesPerWaypoint) {
      reader.fail(line->number, "a waypoint is three numbers 'x y z' (metres), this line has " +
                                    std::to_string(words.size()) +
                                    (words.size() > kValuesPerWaypoint
                                         ? " values (a path file has no contact or view columns)"
                                         : std::string(words.size() == 1 ? " value" : " values")));
    }
    Vec3 waypoint;
    for (std::size_t axis = 0; axis < kValuesPerWaypoint; ++axis) {
      const std::optional<double> value = parse_real(words[axis]);
      if (!value) {
        reader.fail(line->number,
                    std::string(kAxisNames[axis]) + ": not a number: " + quoted(words[axis]));
      }
      if (!std::isfinite(*value)) {
        reader.fail(line->number, std::string(kAxisNames[axis]) +
                                      ": not a finite number: " + quoted(words[axis]));
      }
      waypoint[static_cast<Eigen::Index>(axis)] = *value;
    }
    path.waypoints.push_back(waypoint);
    path.lines.push_back(line->number);
  }
  // One waypoint is a path too: the UAV flies there from the reel and holds.
  if (path.waypoints.empty()) {
    throw InputError(source, "no waypoints (a path file holds one 'x y z' line per waypoint)");
  }
  return path;
}

std::string format_path(const std::vector<Vec3>& waypoints,
                        const std::vector<std::string>& comments) {
  std::string text;
  for (const std::string& comment : comments) {
    // Every line of a comment gets its marker, so no comment text is ever read as a waypoint.
    std::size_t begin = 0;
    while (true) {
      const std::size_t end = comment.find('\n', begin);
      const std::string_view line = std::string_view(comment).substr(
          begin, end == std::string::npos ? std::string::npos : end - begin);
      text += line.empty() ? "#\n" : fmt::format("# {}\n", line);
      if (end == std::string::npos) break;
      begin = end + 1;
    }
  }
  for (const Vec3& waypoint : waypoints) {
    // fmt's "{}" is the shortest decimal that reads back as the same double.
    text += fmt::format("{} {} {}\n", waypoint.x(), waypoint.y(), waypoint.z());
  }
  return text;
}

PathFile read_path(const std::string& path) {
  return parse_path(read_file_bytes(path, kMaxPathFileBytes), path);
}

}  // namespace tava
