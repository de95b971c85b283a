// Contact planning and relaxation along a waypoint path ([Xiao2018plan: contact-point planning,
// Algorithm 4], Algorithm 4).
//
// Walking the waypoints, the planner pushes a contact when the segment from the active anchor
// to the next waypoint loses line of sight, and pops the active contact when the anchor below
// it sees the waypoint again and no obstacle voxel lies in the triangle (previous anchor,
// active contact, waypoint). Where a new contact lies is defined in docs/architecture.md
// ("Where a contact lies"): where the tether grazes the obstacle between the last free and the
// first blocked configuration as the UAV moves along the path segment.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tava/core/types.hpp"
#include "tava/map/tether_margin.hpp"
#include "tava/map/voxel_map.hpp"
#include "tava/tether/contact_stack.hpp"

namespace tava {

class WrapMargin;  // tava/tether/wrap_margin.hpp

struct ContactPlannerConfig {
  double graze_tolerance = 1e-4;  // bisection along a path segment stops this close, metres
  double contact_offset = 0.002;  // a contact sits this far outside the obstacle, metres
  int max_contacts = 8;           // a path that needs more contacts is infeasible
  double max_tether_length = std::numeric_limits<double>::infinity();  // reel's tether, m
  double relax_margin = 0.01;  // obstacle_in_triangle's margin when testing a relaxation, m
  // Planned tethers keep this clearance from objects that forbid contact (a path whose tether
  // would not is infeasible); nullptr: none, the physical rule alone (`tava risk eval`).
  const TetherClearance* clearance = nullptr;
  // Planned free segments wrap an edge or keep the UAV this far from wrapping it (a path whose
  // free tether would not is infeasible); nullptr: no such rule (`tava risk eval`).
  const WrapMargin* wrap_margin = nullptr;
  // Planned contacts lie on an edge at least this far from its ends, metres (a contact at a
  // corner, or nearer an end, makes the path infeasible: clear_of_edge_ends); 0: anywhere.
  double edge_end_margin = 0.0;
  // Whether planned contacts may lie on level edges (on_level_edge: a box's top); false makes a
  // path that wraps one infeasible.
  bool level_edge_contacts = true;
};

struct ContactEvent {
  enum class Kind { kPush, kPop };
  Kind kind = Kind::kPush;
  std::size_t waypoint = 0;      // index of the waypoint at which it happens
  Vec3 point = Vec3::Zero();     // the contact pushed or popped
  ObjectId object = kFreeSpace;  // the obstacle it wraps
  std::size_t depth = 0;         // contacts on the stack after the event
};

// One waypoint of the plan with the contacts active when the UAV is there.
struct PlannedWaypoint {
  Vec3 position = Vec3::Zero();
  std::vector<ContactPoint> stack;  // reel first, active anchor last (ContactStack::entries)
  double static_length = 0.0;       // reel to the active anchor
  double effective_length = 0.0;    // active anchor to the waypoint
  const ContactPoint& active() const { return stack.back(); }
  std::size_t contact_count() const { return stack.size() - 1; }
};

struct ContactPlan {
  std::vector<PlannedWaypoint> waypoints;
  std::vector<ContactEvent> events;
  std::size_t max_contact_count = 0;  // most contacts at once along the path
};

// The waypoints of a path flown with a fixed contact stack (no wrap or release along it): a
// path in open space with the reel's stack, or a path beyond known contacts. For tests,
// benchmarks and hand-made plans; plan_contacts is what finds the contacts of a real path.
std::vector<PlannedWaypoint> waypoints_with_stack(const ContactStack& stack,
                                                  const std::vector<Vec3>& positions);

// Plans the contacts of a path flown from the reel. `map` is the original (not inflated)
// map: the tether may pass through inflated space, contacts form on real obstacle surfaces.
// Throws InfeasibleError naming the waypoint and the object when a contact would form on an
// object whose tether_contact_allowed is false, when more than max_contacts are needed, or
// when the tether would exceed max_tether_length; std::invalid_argument on fewer than one
// waypoint, non-finite coordinates, a reel or waypoint inside an occupied voxel, or a first
// waypoint the reel does not see (the UAV takes off from the reel straight to waypoint 0, so
// the tether starts straight). With config.clearance, InfeasibleError also when a tether
// segment would pass an object that forbids contact within its margin; with
// config.wrap_margin, when a waypoint's free segment would wrap an edge the plan does not wrap
// were the UAV to move less than that margin.
ContactPlan plan_contacts(const VoxelMap& map, const Vec3& reel, const std::vector<Vec3>& path,
                          const ContactPlannerConfig& config = {});

// Where and why planning a path's contacts stopped: the first waypoint that could not be
// planned and the InfeasibleError message plan_contacts throws for it ("waypoint N: ...").
struct ContactPlanFailure {
  std::size_t waypoint = 0;
  std::string message;
};

// A contact plan that may stop short of the path's end.
struct ContactPlanAttempt {
  // Without a failure, plan_contacts' plan. With one: every waypoint before the failing one,
  // and the events up to the failure, those at the failing waypoint before it failed included
  // (max_contact_count counts them too).
  ContactPlan plan;
  std::optional<ContactPlanFailure> failure;
};

// plan_contacts, returning what was planned up to an infeasible waypoint instead of throwing
// InfeasibleError; std::invalid_argument on the same misuse. plan_contacts is this, throwing
// the failure's message.
ContactPlanAttempt try_plan_contacts(const VoxelMap& map, const Vec3& reel,
                                     const std::vector<Vec3>& path,
                                     const ContactPlannerConfig& config = {});

// Whether any occupied voxel's cube overlaps the closed triangle (a, b, c): an exact
// triangle-box test on every occupied voxel near the triangle, not its three projections.
// Voxels the triangle only touches within `margin` metres of a corner are ignored, so a
// contact's own obstacle does not count against it.
bool obstacle_in_triangle(const VoxelMap& map, const Vec3& a, const Vec3& b, const Vec3& c,
                          double margin = 0.0);

// Where a tether anchored at `anchor` first touches an obstacle as its far end moves in a
// straight line from `clear_end` (the anchor sees it) to `blocked_end` (it does not): the
// grazing point on the obstacle's surface, moved `offset` metres out of the obstacle across
// every face of the grazed voxel that the last free tether passes outside of or touches (it
// touches the voxel when it runs exactly through its edge or corner, which line of sight
// allows) and rounded to the nearest 0.1 mm (so that the same contact found from two nearby
// configurations is the same point), and the object touched. `clear_configuration` receives
// the last free position of the far end.
struct GrazingContact {
  Vec3 point = Vec3::Zero();
  ObjectId object = kFreeSpace;
  Vec3 clear_configuration = Vec3::Zero();
};
GrazingContact find_grazing_contact(const VoxelMap& map, const Vec3& anchor, const Vec3& clear_end,
                                    const Vec3& blocked_end, double tolerance, double offset);

}  // namespace tava
