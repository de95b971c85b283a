// The simulated tether's geometry (private to the simulator): where a taut tether wraps an
// obstacle edge, when it unwraps, and where a contact slides to. Independent of the planner's
// contact model (tava/tether): the simulator must not share the planner's assumptions.
#pragma once

#include <optional>

#include "tava/map/ray_cast.hpp"
#include "tava/map/voxel_map.hpp"

namespace tava::sim_detail {

struct TetherGeometryConfig {
  double contact_offset = 0.003;      // a new contact sits this far outside the obstacle, m
  double anchor_clearance = 0.01;     // a segment is not tested this close to its anchor, m
  double bisection_tolerance = 1e-9;  // the grazing UAV position is found to this, metres
};

// Whether `anchor` sees `end`, the first `clearance` metres from the anchor left out: an
// anchor sits a few millimetres outside the obstacle it wraps, and the obstacle there must not
// count as blocking the segment that leaves it. An end within the clearance is seen.
LineOfSight sight_from_anchor(const VoxelMap& map, const Vec3& anchor, const Vec3& end,
                              double clearance);

// A new contact of the tether.
struct Wrap {
  Vec3 contact = Vec3::Zero();      // on the grazed edge, nudged into free space
  ObjectId object = kFreeSpace;     // what it wraps
  Vec3 grazing_end = Vec3::Zero();  // the UAV position at which the tether just grazes
  Vec3 bend = Vec3::Zero();         // unit: (incoming x outgoing) points this way while wrapped
  int edge_axis = -1;               // the axis the grazed edge runs along; -1 at a corner
  double edge_low = 0.0;            // the edge's extent along that axis, world coordinates
  double edge_high = 0.0;
};

// The UAV moved from `clear_end`, which `anchor` sees, to `blocked_end`, which it does not:
// bisects between them for the grazing configuration and returns the contact there. The
// contact sits on the first occupied voxel the grazing segment meets, moved `contact_offset`
// out of it across the faces the grazing point lies on (doubling the offset up to three
// times when that point is not free or not seen from the anchor). Nothing when the segment is
// blocked at the anchor itself or no free point sees the anchor.
std::optional<Wrap> find_wrap(const VoxelMap& map, const Vec3& anchor, const Vec3& clear_end,
                              const Vec3& blocked_end, const TetherGeometryConfig& config);

// How the tether below -> contact -> uav bends, measured along `bend`: positive while it bends
// as it did when the contact formed, negative once it has straightened past the contact.
double bend_side(const Vec3& below, const Vec3& contact, const Vec3& uav, const Vec3& bend);

// The coordinate along `axis` of the point on the line through `contact` parallel to that axis
// where below -> point -> above is shortest (the unfolding: the point divides the projections
// of the two ends on the line in the ratio of their distances from it).
double shortest_along_axis(const Vec3& below, const Vec3& contact, const Vec3& above, int axis);

}  // namespace tava::sim_detail
