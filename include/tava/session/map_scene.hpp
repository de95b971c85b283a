// The map as a Foxglove scene: one entity per object in its colour, primitives as themselves
// (boxes with their yaw, vertical cylinders, spheres, the ground as a slab over the map's
// bounds) and objects from files (an OctoMap, a point cloud) as the voxels of their surface.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>

#include "tava/map/voxel_map.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava {

// A foxglove.SceneUpdate of `map` as built from `spec`. A file object shows at most
// `max_voxel_cubes` surface voxels (the first, in index order; the rest are left out).
nlohmann::json map_scene(const MapSpec& spec, const VoxelMap& map,
                         std::size_t max_voxel_cubes = 200000);

}  // namespace tava
