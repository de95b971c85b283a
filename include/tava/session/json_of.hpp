// Points and vectors in the JSON reports: [x, y, z].
#pragma once

#include <nlohmann/json.hpp>

#include "tava/core/types.hpp"

namespace tava {

nlohmann::json json_of(const Vec3& v);

}  // namespace tava
