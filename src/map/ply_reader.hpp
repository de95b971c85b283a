// PLY meshes and point clouds (format 1.0: ascii, binary_little_endian, binary_big_endian):
// the x, y, z of element vertex; every other element and property is checked and skipped.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tava/core/types.hpp"

namespace tava {

// The finite x, y, z of every vertex, in file order. Throws InputError as read_point_cloud does.
std::vector<Vec3> parse_ply(std::string_view bytes, const std::string& source);

}  // namespace tava
