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

// Whether `contact`, wrapped next above the anchor `below`, turns the tether round a corner: both
// on the same object, on edges that meet at one of its vertices (an end of each within half a
// voxel of an end of the other). Between two such contacts the tether lies along a face; pulled
// taut it slides to the vertex, where it can leave by either edge, and neither the follower's
// single-edge model nor the planner puts it there. The reel (or any `below` not on an edge) never
// makes a corner.
bool wraps_round_corner(const VoxelMap& map, const ContactPoint& below,
                        const ContactPoint& contact);

// Whether the contact lies on a level edge (contact_edge_in, running along x or y): the top of a
// box or a column. A tether draped over one slides along it with every sideways move of the UAV,
// and off its end round the corner; the follower reads it as wrapped or not by a hair.
bool on_level_edge(const VoxelMap& map, const ContactPoint& contact);

// Where the planners may place a contact (ContactPlannerConfig's edge_end_margin and
// level_edge_contacts).
struct ContactPlacementRule {
  double edge_end_margin = 0.0;     // > 0: clear_of_edge_ends, and no corner with the anchor below
                                    // (wraps_round_corner); 0: no such rule
  bool level_edge_contacts = true;  // false: never on a level edge (on_level_edge)
};

// Whether `contact`, wrapped next above `below`, keeps the rule.
bool placeable(const VoxelMap& map, const ContactPoint& below, const ContactPoint& contact,
               const ContactPlacementRule& rule);

}  // namespace tava
