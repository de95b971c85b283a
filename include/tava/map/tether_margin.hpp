// The map a planned tether is checked against: objects that forbid tether contact, grown.
//
// A planned tether that passes such an object by a few centimetres is wrapped around it by the
// first gust: in the simulator, 0.17 m of hover wander at the UAV moved the tether 0.15 m at a
// column it grazed, and the tether wrapped the column the plan had only just cleared. Growing
// those objects by a margin makes the planner keep the tether that far from them; objects that
// allow contact are left as they are, since the tether wraps their real edges.
#pragma once

#include <vector>

#include "tava/map/voxel_map.hpp"

namespace tava {

// A copy of `map` in which every free voxel whose cube lies closer than `margin` metres to the
// cube of a voxel of an object that forbids tether contact belongs to that object (the first
// such object in C order, when two are near). Occupied voxels keep their object, and so do
// the voxels containing `keep_free` (the reel: a tether must be able to leave it). Throws
// std::invalid_argument on a negative or non-finite margin; 0 returns the map unchanged.
VoxelMap with_tether_margin(const VoxelMap& map, double margin,
                            const std::vector<Vec3>& keep_free = {});

}  // namespace tava
