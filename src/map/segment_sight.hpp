// Line of sight along a segment from any ray caster, so the fast caster and the reference
// answer the degenerate cases the same way. Private to the map module.
#pragma once

#include "tava/map/ray_cast.hpp"

namespace tava::detail {

// `cast(map, origin, direction, max_range)` is a ray caster with cast_ray's contract.
template <typename CastRay>
LineOfSight segment_line_of_sight(const VoxelMap& map, const Vec3& from, const Vec3& to,
                                  CastRay cast) {
  LineOfSight sight;
  const Vec3 segment = to - from;
  const double length = segment.norm();
  if (length > 0.0) {
    sight.blocker = cast(map, from, segment, length);
  } else if (const auto voxel = map.geometry().voxel_containing(from);
             voxel && map.occupied(*voxel)) {
    // A segment of one point: blocked only by the voxel it lies in.
    sight.blocker.hit = true;
    sight.blocker.voxel = *voxel;
    sight.blocker.point = from;
    sight.blocker.object = map.object_at(*voxel);
  }
  sight.clear = !sight.blocker.hit;
  return sight;
}

}  // namespace tava::detail
