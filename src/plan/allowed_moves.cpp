#include "allowed_moves.hpp"

#include "tava/plan/moves.hpp"

namespace tava::plan_detail {

std::uint32_t allowed_moves_of(const InflatedMask& free, std::size_t index) {
  const GridGeometry& geometry = free.geometry;
  const auto& offsets = move_offsets();
  const auto is_free = [&](const Index3& voxel) {
    return geometry.contains(voxel) && free.blocked[geometry.index(voxel)] == 0;
  };
  std::uint32_t allowed = 0;
  if (free.blocked[index] != 0) return allowed;
  const Index3 voxel = geometry.voxel_of_index(index);
  for (int move = 0; move < kMoveCount; ++move) {
    const Index3& offset = offsets[static_cast<std::size_t>(move)];
    bool clear = true;
    // Every voxel between: each sub-offset of the move (those with a subset of its axes).
    for (int mask = 1; mask < 8 && clear; ++mask) {
      Index3 partial = Index3::Zero();
      bool subset = true;
      for (int axis = 0; axis < 3; ++axis) {
        if ((mask >> axis) & 1) {
          if (offset[axis] == 0) subset = false;
          partial[axis] = offset[axis];
        }
      }
      if (subset) clear = is_free(voxel + partial);
    }
    if (clear) allowed |= 1U << static_cast<unsigned>(move);
  }
  return allowed;
}

std::vector<std::uint32_t> allowed_moves(const InflatedMask& free) {
  std::vector<std::uint32_t> allowed(free.geometry.voxel_count(), 0);
  for (std::size_t index = 0; index < allowed.size(); ++index) {
    allowed[index] = allowed_moves_of(free, index);
  }
  return allowed;
}

}  // namespace tava::plan_detail
