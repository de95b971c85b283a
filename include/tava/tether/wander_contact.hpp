// Edges the tether may wrap though the plan runs it straight past them (docs/architecture.md,
// "Contacts the wander makes"). A hovering UAV wanders a few decimetres from its waypoint and
// swings its free segment with it: an edge that close to the segment gets wrapped now and
// then, and a follower that did not expect it localizes from the wrong anchor.
#pragma once

#include <optional>

#include "tava/map/voxel_map.hpp"
#include "tava/tether/contact_planner.hpp"
#include "tava/tether/path_follower.hpp"

namespace tava {

struct WanderContactConfig {
  double radius = 0.2;  // m: how far the UAV may wander from a waypoint (the simulator's wander
                        // is 0.1 m per axis; its 95th percentile excursion about 0.28 m)
  int directions = 16;  // ways the far end is moved, evenly spaced round the segment
  double min_anchor_distance = 0.05;  // m: an edge this close to the anchor is its own
};

// The edge the free segment from `anchor` to `end` touches first as `end` moves up to
// `radius` square to the segment, in any of `directions` ways: the grazing contact
// (find_grazing_contact, with `contacts`' tolerance and offset), the way and how far. Nothing
// when every way stays clear, when the segment is blocked already (the plan's contact rule
// handles that), or where only a way that ends inside an obstacle touches.
std::optional<WanderContact> wander_contact(const VoxelMap& map, const Vec3& anchor,
                                            const Vec3& end, const WanderContactConfig& config = {},
                                            const ContactPlannerConfig& contacts = {});

// The follower's lookup over `map` (which must outlive it): each planned waypoint's wander
// contact from its active anchor.
WanderContactLookup wander_contact_lookup(const VoxelMap& map,
                                          const WanderContactConfig& config = {},
                                          const ContactPlannerConfig& contacts = {});

}  // namespace tava
