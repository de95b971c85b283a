// One control tick of waypoint following on tether-based localization alone: update the
// contact stack, localize, run the motion primitive toward the current waypoint and keep the
// camera on the task ([Xiao2018plan: the shifting-origin executor]). Free of vehicle types: the
// executor in `assist` feeds it telemetry and sends its commands.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tava/core/rate_limits.hpp"
#include "tava/tether/contact_planner.hpp"
#include "tava/tether/contact_stack.hpp"
#include "tava/tether/localization.hpp"
#include "tava/tether/primitives.hpp"
#include "tava/tether/view_control.hpp"

namespace tava {

// The straight obstacle edge a planned contact lies on, from one end to the other: a taut
// tether slides along it ([Xiao2018plan: reported results] names the sliding as an error cause).
struct ContactEdge {
  Vec3 low = Vec3::Zero();
  Vec3 high = Vec3::Zero();
};
// The edge of a planned contact, or nothing where it cannot slide (a corner, an unknown edge).
using ContactEdgeLookup = std::function<std::optional<ContactEdge>(const ContactPoint&)>;

// An edge the tether may wrap near a waypoint though the plan runs it straight past: the
// free segment to the waypoint passes within the hover wander of it (wander_contact.hpp).
struct WanderContact {
  Vec3 point = Vec3::Zero();        // on the edge, the planner's offset out of the obstacle
  ObjectId object = kFreeSpace;     // the obstacle
  Vec3 toward_wrap = Vec3::Zero();  // unit: the UAV moving this way from the waypoint wraps it
  double wander_needed = 0.0;       // m: how far it must move that way
};
// The wander contact of a planned waypoint (its active anchor and position), or nothing.
using WanderContactLookup = std::function<std::optional<WanderContact>(const PlannedWaypoint&)>;

// Contact feedback: each tick the contacts of the stack are moved along their edges to where
// a taut frictionless tether would lie given the measured direction of the free segment, and
// the UAV is localized from there (docs/architecture.md, "Tether-based localization").
struct ContactFeedbackConfig {
  ContactEdgeLookup edge;       // empty: contacts stay where they were planned
  int max_sweeps = 200;         // Gauss-Seidel sweeps over the contacts, at most
  double tolerance = 1e-7;      // m: they stop once no contact moves farther in a sweep
  double min_edge_sine = 0.05;  // a free segment closer to parallel with the edge gives no fix
};

struct PathFollowerConfig {
  PrimitiveKind primitive = PrimitiveKind::kPosition;             // which motion primitive flies
  LocalizationModel localization = LocalizationModel::kCatenary;  // how position is estimated
  double acceptance_radius = 0.4;      // m: a waypoint is reached within this distance
  bool require_view_on_target = true;  // and only when yaw and pitch are within tolerance
  PositionControlConfig position;
  VelocityControlConfig velocity;
  ViewControlConfig view;
  ContactFeedbackConfig contact_feedback;
  // Localize (and fly) with only the planned contacts the tether wraps (the plan switches
  // contacts per waypoint; the tether when the UAV crosses the wrap line). A contact counts
  // as wrapped while the free segment, read as if it were not, leaves on the side the plan
  // bends to: a new one once past straight by more than `unwrapped_side`, one wrapped last
  // tick until it is back past straight by more than `release_side` (sines of the angles;
  // 0.05 is the simulator's 3 degree release). docs/architecture.md, "Which contacts".
  bool check_wrap_side = true;
  double unwrapped_side = 0.0;
  double release_side = 0.05;
  // Each waypoint's wander contact joins its candidates, above the planned ones, and the side
  // test decides whether the tether wraps it (needs check_wrap_side). Empty: planned contacts
  // only. docs/architecture.md, "Contacts the wander makes".
  WanderContactLookup wander_contact;
};

struct FollowerCommand {
  TetherRateCommand tether;
  ViewRateCommand view;
};

struct FollowerStatus {
  std::size_t waypoint = 0;            // index of the waypoint being flown to
  bool finished = false;               // the last waypoint was reached; commands hold position
  bool holding = false;                // inputs went bad: the command is zero until they recover
  std::string hold_reason;             // why, when holding
  Vec3 estimate = Vec3::Zero();        // localized position (last good one when holding)
  std::size_t contact_count = 0;       // contacts on the follower's planned stack
  double contact_shift = 0.0;          // m: how far feedback moved the active anchor from its plan
  std::size_t wrapped_count = 0;       // contacts the tether wraps by the reading (anchored)
  bool used_position_in_cone = false;  // the composite switched to position control this tick
};

class PathFollower {
 public:
  // `path` as planned (each waypoint with its contact stack); `view_target` is where the
  // camera looks. The reel is path[0].stack[0]; the reel entries of later waypoints are not
  // read. Throws std::invalid_argument on an empty path, a waypoint without a stack,
  // non-finite positions, or a negative or non-finite rate limit.
  PathFollower(std::vector<PlannedWaypoint> path, const Vec3& view_target, const RateLimits& limits,
               const PathFollowerConfig& config = {});

  // One tick: `reading` and `view` are the latest telemetry, `dt` > 0 the seconds since the
  // previous tick. Non-finite inputs or dt, or a negative tether length, make the follower
  // hold (zero rates, the last estimate kept) and say why; it resumes on good inputs.
  FollowerCommand tick(const TetherReading& reading, const ViewAngles& view, double dt);

  const FollowerStatus& status() const { return status_; }
  // The planned stack of the waypoint being flown to.
  const ContactStack& stack() const { return stack_; }
  // The stack the UAV was last localized with: the planned one, or the prefix of it the tether
  // wraps, with the contacts moved by feedback.
  const ContactStack& anchored_stack() const { return anchored_; }
  const std::vector<PlannedWaypoint>& path() const { return path_; }

 private:
  // Makes the follower's stack the waypoint's planned one (pops what is not in the planned
  // prefix, pushes the rest); returns whether it changed, resetting the position loops then.
  bool sync_stack(const PlannedWaypoint& waypoint);
  FollowerCommand hold(const char* reason);
  // The position from a reading with the contacts the tether wraps (wrapped_prefix), moved by
  // feedback (kept in anchored_, and what the loops fly about); NaN when the reading is
  // negative.
  Vec3 locate(const TetherReading& reading);
  // The contacts the tether may wrap: the first `count` entries (reel included) of waypoint
  // `source`'s candidate stack.
  struct Candidates {
    std::size_t source;
    std::size_t count;
  };
  // The current waypoint's stack or, after planned pops, the deepest stack the tether wrapped
  // since the plan last diverged (it may not have released those contacts, or may wrap them
  // again).
  Candidates candidates() const;
  // Whether the tether wraps candidate `top` (the reading's free segment leaves it on the
  // wrapped side; for a contact not wrapped last tick, also past its edge's extent).
  bool wraps(const Candidates& candidates, std::size_t top, const TetherReading& reading) const;
  // The deepest prefix of the candidates the reading reaches, less the top contacts the tether
  // does not wrap (check_wrap_side).
  ContactStack wrapped_prefix(const Candidates& candidates, const TetherReading& reading) const;
  // `base` (a prefix of waypoint `source`'s stack) with each contact that has an edge moved to
  // where a taut frictionless tether lies.
  ContactStack reanchor(const ContactStack& base, std::size_t source,
                        const TetherReading& reading) const;
  TetherRateCommand tether_command(const TetherReading& reading, double dt);

  std::vector<PlannedWaypoint> path_;
  // Per waypoint, the contacts the tether may wrap there: the planned stack, then the wander
  // contact where there is one. What candidates(), wraps() and wrapped_prefix() read.
  std::vector<std::vector<ContactPoint>> candidate_stacks_;
  Vec3 view_target_;
  RateLimits limits_;
  PathFollowerConfig config_;
  ContactStack stack_;
  ContactStack anchored_;          // what the UAV is localized with and the loops fly about
  std::size_t wrapped_count_ = 0;  // contacts on anchored_ at the last tick
  ContactStack last_wrapped_;      // last tick's wrapped contacts, as planned (not moved)
  std::size_t kept_source_ = 0;    // the deepest stack wrapped since the plan diverged: whose
  std::size_t kept_count_ = 0;     // and how many contacts of it
  // The edge of every candidate contact, per waypoint and entry (entry 0, the reel: none).
  std::vector<std::vector<std::optional<ContactEdge>>> edges_;
  // At every candidate contact, per waypoint and entry, the unit normal of the plane the
  // tether sweeps across as it wraps, pointing to the wrapped side (zero where the plan runs
  // straight; entry 0 unused).
  std::vector<std::vector<Vec3>> wrap_sides_;
  PositionPrimitive position_;
  bool position_in_use_ = false;  // position control ran last tick (else its state is stale)
  FollowerStatus status_;
};

}  // namespace tava
