// Scene primitives and how they fill voxels.
#pragma once

#include <variant>

#include "tava/map/voxel_map.hpp"

namespace tava {

struct BoxPrimitive {
  Vec3 center = Vec3::Zero();
  Vec3 size = Vec3::Ones();  // full edge lengths along the box's own x, y, z
  double yaw = 0.0;          // rotation about +z, radians
};

// A vertical cylinder standing on its base.
struct CylinderPrimitive {
  Vec3 base_center = Vec3::Zero();
  double radius = 0.5;
  double height = 1.0;
};

struct SpherePrimitive {
  Vec3 center = Vec3::Zero();
  double radius = 0.5;
};

// The half-space below `height`: fills every voxel whose cube reaches below it.
struct GroundPrimitive {
  double height = 0.0;
};

using Primitive = std::variant<BoxPrimitive, CylinderPrimitive, SpherePrimitive, GroundPrimitive>;

// Whether the primitive overlaps the axis-aligned cube [lo, hi] with positive volume. Touching
// at a face does not count, so a box whose faces lie on voxel faces fills exactly the voxels
// inside it; anything thinner than a voxel still fills the voxels it passes through, so thin
// walls never vanish from the map.
bool overlaps_cube(const Primitive& primitive, const Vec3& lo, const Vec3& hi);

// Fills every voxel the primitive overlaps with `id`; returns how many voxels it filled.
std::size_t rasterize(const Primitive& primitive, ObjectId id, VoxelMap& map);

}  // namespace tava
