// OctoMap import (.bt binary and .ot full trees, via liboctomap).
#pragma once

#include <string>
#include <vector>

#include "tava/map/voxel_map.hpp"

namespace tava {

// An occupied leaf of an octree: an axis-aligned cube.
struct OccupiedCube {
  Vec3 center = Vec3::Zero();
  double size = 0.0;  // edge length, metres
};

// Reads the occupied leaves of an OctoMap file. Throws InputError on an empty, truncated,
// malformed or hostile file, or one whose tree is not an occupancy OcTree.
std::vector<OccupiedCube> read_octomap(const std::string& path);

// The same from bytes in memory; `source` names them in errors. `format` is "bt" or "ot".
std::vector<OccupiedCube> parse_octomap(const std::string& bytes, const std::string& format,
                                        const std::string& source);

// Fills every voxel whose cube overlaps an occupied leaf with `id` (leaves coarser than the
// map fill several voxels; finer ones fill the voxel they sit in); returns the count.
std::size_t rasterize_cubes(const std::vector<OccupiedCube>& cubes, ObjectId id, VoxelMap& map);

}  // namespace tava
