// libFuzzer target: the path reader must answer any bytes with waypoints or an InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "tava/core/error.hpp"
#include "tava/io/path_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const tava::PathFile path = tava::parse_path(bytes, "fuzz.txt");
    // What it returns keeps its promises: one or more finite waypoints, each with its line.
    if (path.waypoints.empty() || path.lines.size() != path.waypoints.size()) std::abort();
    for (const tava::Vec3& waypoint : path.waypoints) {
      if (!waypoint.allFinite()) std::abort();
    }
    // Written back, they read back as they are.
    if (tava::parse_path(tava::format_path(path.waypoints), "fuzz.txt").waypoints !=
        path.waypoints) {
      std::abort();
    }
  } catch (const tava::InputError&) {
  }
  return 0;
}
