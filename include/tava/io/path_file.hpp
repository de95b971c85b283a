// Waypoint path files: one waypoint `x y z` per line, metres, world frame (docs/formats.md,
// "Path files"). What `tava tether contacts` and `tava fly` read.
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
// file with fewer than two waypoints.
PathFile read_path(const std::string& path);

// The same from text in memory; `source` names it in errors.
PathFile parse_path(const std::string& text, const std::string& source);

}  // namespace tava
