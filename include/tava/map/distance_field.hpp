// Exact Euclidean distance transform (Felzenszwalb-Huttenlocher separable passes).
#pragma once

#include <cstdint>
#include <vector>

#include "tava/map/scalar_field.hpp"
#include "tava/map/voxel_map.hpp"

namespace tava {

struct DistanceFieldConfig {
  int threads = 0;  // OpenMP threads for the row passes; 0 = OpenMP's default, 1 = serial
};

// Squared distance, in voxel units, from each voxel centre to the nearest voxel with
// occupied[index] != 0; C-order grid of `dims`. Voxels outside the grid count as free, so a
// grid without any occupied voxel yields +infinity everywhere. Exact for distances below 4096
// voxels (float holds whole numbers to 2^24). Throws std::invalid_argument when `occupied`
// does not have dims' voxel count or config.threads is negative.
std::vector<float> squared_distance_transform(const std::vector<std::uint8_t>& occupied,
                                              const Index3& dims,
                                              const DistanceFieldConfig& config = {});

// Metres from each voxel centre to the nearest occupied voxel centre; 0 inside obstacles,
// +infinity everywhere when the map has no obstacle.
ScalarField compute_distance_field(const VoxelMap& map, const DistanceFieldConfig& config = {});

}  // namespace tava
