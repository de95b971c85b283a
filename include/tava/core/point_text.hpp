// How messages and logs write a point: "(x, y, z)" in metres, to the millimetre.
#pragma once

#include <string>

#include "tava/core/types.hpp"

namespace tava {

std::string describe_point(const Vec3& point);

}  // namespace tava
