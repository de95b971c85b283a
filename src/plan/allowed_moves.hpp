// Which of the 26 moves leave each free voxel safely: shared by every search in `plan`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tava/map/inflation.hpp"

namespace tava::plan_detail {

// Bit m is set when move m from the voxel is allowed: the target and every voxel of the
// move's bounding box are free, so the straight segment stays in free cubes.
std::vector<std::uint32_t> allowed_moves(const InflatedMask& free);
// The same for one voxel (flat index); 0 for a blocked one.
std::uint32_t allowed_moves_of(const InflatedMask& free, std::size_t index);

}  // namespace tava::plan_detail
