#include "tava/plan/moves.hpp"

namespace tava {

const std::array<Index3, kMoveCount>& move_offsets() {
  static const std::array<Index3, kMoveCount> kOffsets = [] {
    std::array<Index3, kMoveCount> offsets;
    int n = 0;
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        for (int dk = -1; dk <= 1; ++dk) {
          if (di != 0 || dj != 0 || dk != 0) offsets[n++] = Index3(di, dj, dk);
        }
      }
    }
    return offsets;
  }();
  return kOffsets;
}

// Lexicographic order is symmetric about the missing centre: move n's opposite is 25 - n.
int opposite_move(int move) { return kMoveCount - 1 - move; }

}  // namespace tava
