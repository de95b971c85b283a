// The obstacle edge a planned tether contact lies on, from the map: what the follower's
// contact feedback slides the contact along (docs/architecture.md, "Tether-based
// localization and control").
#pragma once

#include <optional>

#include "tava/map/voxel_map.hpp"
#include "tava/tether/contact_stack.hpp"
#include "tava/tether/path_follower.hpp"

namespace tava {

// A planned contact sits within this fraction of a voxel of the faces it grazes (the planner's
// offset is 2 mm; docs/architecture.md, "Where a contact lies").
inline constexpr double kContactFaceTolerance = 0.1;

// The contact lies near two voxel faces of an occupied cube of its object; the edge runs along
// the third axis as long as that object fills the cubes behind it and the cube the contact is
// in stays free. A contact near one face or three (a corner) has no edge: nullopt.
std::optional<ContactEdge> contact_edge_in(const VoxelMap& map, const ContactPoint& contact,
                                           double face_tolerance = kContactFaceTolerance);

}  // namespace tava
