// Slow, obviously correct versions of the map kernels, for tests and benchmarks to compare
// the fast ones against. Private to the map module; not part of libtava's interface.
#pragma once

#include <cstdint>
#include <vector>

#include "tava/map/ray_cast.hpp"
#include "tava/map/scalar_field.hpp"
#include "tava/map/visibility_field.hpp"
#include "tava/map/voxel_map.hpp"

namespace tava::reference {

// Squared distance in voxels from each voxel centre to the nearest occupied voxel centre, by
// trying every occupied voxel: O(voxels x obstacles). +infinity where there is none.
std::vector<float> squared_distance_transform(const std::vector<std::uint8_t>& occupied,
                                              const Index3& dims);

// cast_ray by exact enumeration: every time the ray crosses a grid plane is listed and sorted,
// and the voxel of each stretch between two crossings is found from its midpoint, with the
// start point's own voxel checked first. Same contract as tava::cast_ray.
RayHit cast_ray(const VoxelMap& map, const Vec3& origin, const Vec3& direction, double max_range);
LineOfSight line_of_sight(const VoxelMap& map, const Vec3& from, const Vec3& to);

// The visibility field by one tava::cast_ray per free voxel and direction, on one thread:
// the naive per-voxel DDA the fast field is measured against.
ScalarField visibility_field(const VoxelMap& map, const VisibilityConfig& config);

}  // namespace tava::reference
