// Random segments for the tether tests.
#pragma once

#include <optional>

#include "tava/map/ray_cast.hpp"
#include "tava/map/voxel_map.hpp"

namespace tava::test_support {

// Whether `a` to `b` can be a free tether segment: both ends in free voxels of the map, each
// seeing the other.
inline bool free_segment(const VoxelMap& map, const Vec3& a, const Vec3& b) {
  const std::optional<Index3> a_voxel = map.geometry().voxel_containing(a);
  const std::optional<Index3> b_voxel = map.geometry().voxel_containing(b);
  return a_voxel && b_voxel && !map.occupied(*a_voxel) && !map.occupied(*b_voxel) &&
         line_of_sight(map, a, b).clear;
}

}  // namespace tava::test_support
