// Random maps for the map module's tests and benchmarks (header only, fixed seeds).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "tava/core/random.hpp"
#include "tava/map/voxel_map.hpp"

namespace tava::test_support {

// A C-order occupancy grid where each voxel is occupied with probability `density`.
inline std::vector<std::uint8_t> random_occupancy(const Index3& dims, double density, Rng& rng) {
  const GridGeometry grid{Vec3::Zero(), 1.0, dims};
  std::bernoulli_distribution occupied(density);
  std::vector<std::uint8_t> occupancy(grid.voxel_count());
  for (auto& voxel : occupancy) {
    voxel = occupied(rng) ? 1 : 0;
  }
  return occupancy;
}

// A map on `grid` whose voxels are filled with probability `density`, each by one of
// `object_count` objects ("object-1", ...) chosen at random.
inline VoxelMap random_map(const GridGeometry& grid, double density, int object_count, Rng& rng) {
  VoxelMap map(grid);
  for (int n = 1; n <= object_count; ++n) {
    map.add_object({"object-" + std::to_string(n), {128, 128, 128}, false});
  }
  std::bernoulli_distribution occupied(density);
  std::uniform_int_distribution<int> object(1, object_count);
  for (std::size_t index = 0; index < grid.voxel_count(); ++index) {
    if (occupied(rng)) {
      map.set(index, static_cast<ObjectId>(object(rng)));
    }
  }
  return map;
}

}  // namespace tava::test_support
