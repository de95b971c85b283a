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

// Whether a contact lies on an edge (contact_edge_in) at least `margin` metres from both its
// ends: where a taut tether can slide along it without slipping off an end or round a corner
// onto another edge, which the follower's single-edge model cannot follow. Always true for a
// margin of 0 (no rule).
bool clear_of_edge_ends(const VoxelMap& map, const ContactPoint& contact, double margin);

}  // namespace tava
