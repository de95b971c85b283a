// The 26 moves between neighbouring voxels of a 3-D grid.
#pragma once

#include <array>

#include "tava/core/types.hpp"

namespace tava {

inline constexpr int kMoveCount = 26;
// Stands for "no move yet": the incoming direction of the start state.
inline constexpr int kNoMove = kMoveCount;

// The offsets (di, dj, dk) in {-1, 0, 1}^3 \ {0}, in lexicographic order.
const std::array<Index3, kMoveCount>& move_offsets();

// The move whose offset is the opposite of `move`.
int opposite_move(int move);

}  // namespace tava
