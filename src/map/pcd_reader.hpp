// PCD point clouds (PCL's format, header versions 0.5 to 0.7): DATA ascii, binary and
// binary_compressed.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tava/core/types.hpp"

namespace tava {

// The finite x, y, z of every point, in file order. Throws InputError as read_point_cloud does.
std::vector<Vec3> parse_pcd(std::string_view bytes, const std::string& source);

}  // namespace tava
