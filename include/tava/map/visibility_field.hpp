// Visibility field: the mean free length of an isovist from each free voxel.
#pragma once

#include <vector>

#include "tava/map/scalar_field.hpp"
#include "tava/map/voxel_map.hpp"

namespace tava {

struct VisibilityConfig {
  int ray_count = 64;       // isovist rays per voxel, evenly spread on the sphere
  double max_range = 10.0;  // metres; longer free rays count as this long
  int threads = 0;          // OpenMP threads; 0 = OpenMP's default, 1 = serial
};

// `count` unit directions evenly spread on the sphere (a Fibonacci lattice), deterministic.
std::vector<Vec3> sphere_directions(int count);

// For each free voxel: the mean, over the config's directions, of the free length of a ray
// from the voxel centre, stopping at the first occupied voxel, the map's boundary never
// stopping it (outside is free), capped at max_range. Occupied voxels get 0. The paper uses
// this mean isovist length as its visibility risk element. Throws std::invalid_argument on a
// ray_count below 1, a negative or non-finite max_range, or negative threads.
ScalarField compute_visibility_field(const VoxelMap& map, const VisibilityConfig& config = {});

}  // namespace tava
