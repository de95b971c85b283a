// Ray casting (Amanatides-Woo voxel traversal) and line of sight.
#pragma once

#include "tava/map/voxel_map.hpp"

namespace tava {

struct RayHit {
  bool hit = false;               // an occupied voxel was met within range
  Index3 voxel = Index3::Zero();  // the first occupied voxel
  Vec3 point = Vec3::Zero();      // where the ray enters that voxel
  double distance = 0.0;          // from the ray's origin to `point`, metres
  ObjectId object = kFreeSpace;   // the object that fills the voxel
};

// Walks the voxels a ray crosses, from `origin` along `direction` (need not be unit length,
// must be non-zero) up to `max_range` metres, and returns the first occupied one. Space
// outside the grid is free: a ray that starts outside enters at the grid's boundary, and a
// ray leaving the grid ends. A ray that starts in an occupied voxel hits it at distance 0.
//
// On faces: the ray visits the voxel holding its origin (voxel (i, j, k) holds the half-open
// cube [i, i+1) x [j, j+1) x [k, k+1), the grid's max faces belong to the last voxel), then
// every voxel it passes through for a positive length. A ray through an edge or a corner
// skips the voxels it only touches there; one along a face runs in the voxels above it; one
// from outside that only touches the grid's box misses. A voxel entered at exactly max_range
// still counts. Throws std::invalid_argument on a zero or non-finite direction, a non-finite
// origin, or a negative or NaN max_range (+infinity is fine).
RayHit cast_ray(const VoxelMap& map, const Vec3& origin, const Vec3& direction, double max_range);

// Whether the straight segment from `from` to `to` crosses no occupied voxel, end points
// included (the voxels are those cast_ray visits up to the segment's length).
struct LineOfSight {
  bool clear = true;
  RayHit blocker;  // when not clear: which object blocks the view, and where

  explicit operator bool() const { return clear; }
};

LineOfSight line_of_sight(const VoxelMap& map, const Vec3& from, const Vec3& to);

}  // namespace tava
