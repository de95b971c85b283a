// Waypoint path files: one waypoint `x y z` per line, metres, world frame (docs/formats.md,
// "Path files"). What `tava tether contacts`, `tava fly` and `tava risk eval` read and
// `tava plan --path-out` writes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tava/core/types.hpp"

namespace tava {

// A path of a few thousand waypoints takes some 100 kB; a larger file is refused unread.
inline constexpr std::size_t kMaxPathFileBytes = std::size_t{16} << 20;

struct PathFile {
  std::vector<Vec3> waypoints;
  std::vector<int> lines;  // the 1-based line of each waypoint, for error messages
};

// Reads and parses a path file. Throws InputError (file:line: what) on a missing, unreadable
// or oversized file, a line without exactly three numbers, a number that is not finite, and a
// file without a waypoint. One waypoint is a path: the UAV flies there from the reel and holds.
PathFile read_path(const std::string& path);

// The same from text in memory; `source` names it in errors.
PathFile parse_path(const std::string& text, const std::string& source);

// The text of a path file: each of `comments` as '#' lines (one per line of its text), then one
// line per waypoint, each coordinate in the shortest decimal form that parses back to the same
// double, so parse_path gives back exactly `waypoints`.
std::string format_path(const std::vector<Vec3>& waypoints,
                        const std::vector<std::string>& comments = {});

}  // namespace tava
