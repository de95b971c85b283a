// One control tick of waypoint following on tether-based localization alone: update the
// contact stack, localize, run the motion primitive toward the current waypoint and keep the
// camera on the task (cited-methods §2.4, §5, §7.4). Free of vehicle types: the executor in
// `assist` feeds it telemetry and sends its commands.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tava/core/rate_limits.hpp"
#include "tava/tether/contact_planner.hpp"
#include "tava/tether/contact_stack.hpp"
#include "tava/tether/localization.hpp"
#include "tava/tether/primitives.hpp"
#include "tava/tether/view_control.hpp"

namespace tava {

struct PathFollowerConfig {
  PrimitiveKind primitive = PrimitiveKind::kPosition;             // which motion primitive flies
  LocalizationModel localization = LocalizationModel::kCatenary;  // how position is estimated
  double acceptance_radius = 0.4;      // m: a waypoint is reached within this distance
  bool require_view_on_target = true;  // and only when yaw and pitch are within tolerance
  PositionControlConfig position;
  VelocityControlConfig velocity;
  ViewControlConfig view;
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
  std::size_t contact_count = 0;       // contacts on the follower's stack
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
  const ContactStack& stack() const { return stack_; }
  const std::vector<PlannedWaypoint>& path() const { return path_; }

 private:
  // Makes the follower's stack the waypoint's planned one (pops what is not in the planned
  // prefix, pushes the rest); returns whether it changed, resetting the position loops then.
  bool sync_stack(const PlannedWaypoint& waypoint);
  FollowerCommand hold(const char* reason);
  // The position from a reading with the follower's stack or, when the reading is shorter
  // than its static length, with the deepest prefix of it the reading reaches; NaN when the
  // reading is negative.
  Vec3 locate(const TetherReading& reading) const;
  TetherRateCommand tether_command(const TetherReading& reading, double dt);

  std::vector<PlannedWaypoint> path_;
  Vec3 view_target_;
  RateLimits limits_;
  PathFollowerConfig config_;
  ContactStack stack_;
  PositionPrimitive position_;
  bool position_in_use_ = false;  // position control ran last tick (else its state is stale)
  FollowerStatus status_;
};

}  // namespace tava
