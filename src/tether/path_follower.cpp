#include "tava/tether/path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace tava {
namespace {

// Two contacts are the same when they wrap the same object this close together, metres
// (planned stacks copy their entries, so in practice they are bit-equal).
constexpr double kSameContactDistance = 1e-9;
// Step of the central differences of the catenary's closed forms in the sensed elevation, rad.
constexpr double kCatenaryDifferenceStep = 1e-6;

// The parameter along the edge (0 at edge.low) of the point where below -> point -> above is
// shortest: unfolded about the edge's line, it divides the two ends' projections in the ratio
// of their distances from the line.
double shortest_on_edge(const Vec3& below, const Vec3& above, const Vec3& low,
                        const Vec3& direction) {
  const double below_along = (below - low).dot(direction);
  const double above_along = (above - low).dot(direction);
  const double below_off = ((below - low) - below_along * direction).norm();
  const double above_off = ((above - low) - above_along * direction).norm();
  const double total = below_off + above_off;
  if (!(total > 0.0)) {
    return below_along;
  }
  return below_along + (above_along - below_along) * below_off / total;
}

bool same_contact(const ContactPoint& a, const ContactPoint& b) {
  return a.object == b.object && (a.point - b.point).norm() <= kSameContactDistance;
}

// The velocity primitive moves the chord of the free segment; the vehicle's loops act on what
// the sensors measure (arc length, tangent angles). Chord rates become sensor rates through
// the derivatives of the catenary's closed forms: theta_s' = theta_r' / (d theta_r / d theta_s)
// and, with L_arc = L_chord / rho(theta_s), L_arc' = L_chord' / rho - L_chord rho' theta_s' /
// rho^2. The azimuth is not corrected. The straight model maps rates to themselves.
TetherRateCommand sensed_rates(const TetherCoordinates& chord, const TetherRateCommand& rates,
                               LocalizationModel model) {
  if (model == LocalizationModel::kStraight) {
    return rates;
  }
  const double sensed_elevation = catenary_sensed_elevation(chord.elevation);
  const double low = std::max(sensed_elevation - kCatenaryDifferenceStep, -std::numbers::pi / 2);
  const double high = std::min(sensed_elevation + kCatenaryDifferenceStep, std::numbers::pi / 2);
  const double elevation_slope =
      (catenary_chord_elevation(high) - catenary_chord_elevation(low)) / (high - low);
  const double ratio = catenary_chord_ratio(sensed_elevation);
  const double ratio_slope =
      (catenary_chord_ratio(high) - catenary_chord_ratio(low)) / (high - low);
  const double sensed_elevation_rate = rates.elevation_rate / elevation_slope;
  const double arc_rate = rates.length_rate / ratio -
                          chord.length * ratio_slope * sensed_elevation_rate / (ratio * ratio);
  return {arc_rate, sensed_elevation_rate, rates.azimuth_rate};
}

}  // namespace

PathFollower::PathFollower(std::vector<PlannedWaypoint> path, const Vec3& view_target,
                           const RateLimits& limits, const PathFollowerConfig& config)
    : path_(std::move(path)),
      view_target_(view_target),
      limits_(limits),
      config_(config),
      stack_(path_.empty() || path_.front().stack.empty() ? Vec3::Zero()
                                                          : path_.front().stack.front().point),
      anchored_(stack_),
      command_stack_(stack_),
      position_(config.position, limits) {
  if (path_.empty()) {
    throw std::invalid_argument("PathFollower: the path is empty");
  }
  for (std::size_t index = 0; index < path_.size(); ++index) {
    const PlannedWaypoint& waypoint = path_[index];
    if (waypoint.stack.empty()) {
      throw std::invalid_argument("PathFollower: waypoint " + std::to_string(index) +
                                  " has no contact stack (it needs at least the reel)");
    }
    bool finite = waypoint.position.allFinite();
    for (const ContactPoint& contact : waypoint.stack) {
      finite = finite && contact.point.allFinite();
    }
    if (!finite) {
      throw std::invalid_argument("PathFollower: waypoint " + std::to_string(index) +
                                  " is not finite");
    }
  }
  if (!view_target_.allFinite()) {
    throw std::invalid_argument("PathFollower: the view target is not finite");
  }
  if (!std::isfinite(limits_.yaw) || limits_.yaw < 0.0 || !std::isfinite(limits_.gimbal) ||
      limits_.gimbal < 0.0) {
    throw std::invalid_argument("PathFollower: yaw and gimbal limits must be finite and >= 0");
  }
  if (config_.contact_feedback.max_sweeps < 0 || !(config_.contact_feedback.tolerance >= 0.0) ||
      !(config_.contact_feedback.min_edge_sine >= 0.0)) {
    throw std::invalid_argument(
        "PathFollower: contact feedback needs sweeps, tolerance, sine >= 0");
  }
  edges_.resize(path_.size());
  for (std::size_t index = 0; index < path_.size(); ++index) {
    const std::vector<ContactPoint>& planned = path_[index].stack;
    edges_[index].resize(planned.size());
    for (std::size_t entry = 1; entry < planned.size() && config_.contact_feedback.edge; ++entry) {
      edges_[index][entry] = config_.contact_feedback.edge(planned[entry]);
    }
  }
  sync_stack(path_.front());
  anchored_ = stack_;
  command_stack_ = stack_;
  status_.contact_count = stack_.contact_count();
  status_.estimate = stack_.reel();
}

bool PathFollower::sync_stack(const PlannedWaypoint& waypoint) {
  const std::vector<ContactPoint>& planned = waypoint.stack;
  // Entry 0 is the reel in both.
  std::size_t common = 1;
  while (common < stack_.entries().size() && common < planned.size() &&
         same_contact(stack_.entries()[common], planned[common])) {
    ++common;
  }
  bool changed = false;
  while (stack_.entries().size() > common) {
    stack_.pop();
    changed = true;
  }
  for (std::size_t index = common; index < planned.size(); ++index) {
    stack_.push(planned[index].point, planned[index].object);
    changed = true;
  }
  if (changed) {
    position_.reset();  // the angles now refer to another anchor
  }
  return changed;
}

FollowerCommand PathFollower::hold(const char* reason) {
  status_.holding = true;
  status_.hold_reason = reason;
  status_.used_position_in_cone = false;
  position_in_use_ = false;
  return {};
}

ContactStack PathFollower::reanchor(const ContactStack& base, const TetherReading& reading) const {
  const std::vector<std::optional<ContactEdge>>& edges = edges_[status_.waypoint];
  const std::vector<ContactPoint>& entries = base.entries();
  bool any_edge = false;
  for (std::size_t index = 1; index < entries.size() && index < edges.size(); ++index) {
    any_edge = any_edge || edges[index].has_value();
  }
  if (!any_edge || config_.contact_feedback.max_sweeps == 0) {
    return base;
  }
  // The direction of the free segment's chord, from the sensed angles alone.
  const Vec3 outgoing = to_cartesian(
      chord_of_free_segment({1.0, reading.elevation, reading.azimuth}, config_.localization));
  std::vector<Vec3> points;
  points.reserve(entries.size());
  for (const ContactPoint& entry : entries) {
    points.push_back(entry.point);
  }
  const std::size_t top = points.size() - 1;
  // Gauss-Seidel on the frictionless equilibrium: each contact where the tether through its
  // neighbours is shortest; the active one where its incoming segment makes the same angle
  // with the edge as the measured outgoing one (the tension's component along the edge
  // balances). On parallel edges (a shaft's) this is the unfolded straight line.
  for (int sweep = 0; sweep < config_.contact_feedback.max_sweeps; ++sweep) {
    double largest_move = 0.0;
    for (std::size_t index = 1; index <= top && index < edges.size(); ++index) {
      if (!edges[index]) {
        continue;
      }
      const Vec3& low = edges[index]->low;
      const Vec3 span = edges[index]->high - low;
      const double length = span.norm();
      if (!(length > 0.0)) {
        continue;
      }
      const Vec3 direction = span / length;
      double along = 0.0;
      if (index < top) {
        along = shortest_on_edge(points[index - 1], points[index + 1], low, direction);
      } else {
        const double cosine = outgoing.dot(direction);
        const double sine = std::sqrt(std::max(0.0, 1.0 - cosine * cosine));
        if (sine < config_.contact_feedback.min_edge_sine) {
          continue;
        }
        const Vec3 from_below = low - points[index - 1];
        const double below_along = from_below.dot(direction);
        const double below_off = (from_below - below_along * direction).norm();
        along = cosine * below_off / sine - below_along;
      }
      const Vec3 moved = low + direction * std::clamp(along, 0.0, length);
      largest_move = std::max(largest_move, (moved - points[index]).norm());
      points[index] = moved;
    }
    if (largest_move <= config_.contact_feedback.tolerance) {
      break;
    }
  }
  ContactStack moved(points.front());
  for (std::size_t index = 1; index < points.size(); ++index) {
    moved.push(points[index], entries[index].object);
  }
  return moved;
}

Vec3 PathFollower::locate(const TetherReading& reading) {
  command_stack_ = reanchor(stack_, reading);
  anchored_ = command_stack_;
  Vec3 planned = localize(anchored_, reading, config_.localization);
  if (!planned.allFinite() && command_stack_.contact_count() > 0) {
    anchored_ = stack_;  // the plan's contacts, should the moved ones not fit the reading
    planned = localize(anchored_, reading, config_.localization);
  }
  if (planned.allFinite() || stack_.contact_count() == 0) {
    return planned;  // NaN from the reel alone: the reading itself is negative
  }
  // Shorter than the planned static length: the tether has not wrapped the newest planned
  // contacts yet (the plan switches contacts per waypoint, the tether where it grazes), or a
  // contact slipped. The deepest prefix of the stack the reading can reach is the tether
  // as it is.
  ContactStack wrapped(stack_.reel());
  for (std::size_t index = 1; index < stack_.entries().size(); ++index) {
    const ContactPoint& contact = stack_.entries()[index];
    if (contact.static_length > reading.arc_length + kFreeLengthTolerance) {
      break;
    }
    wrapped.push(contact.point, contact.object);
  }
  anchored_ = reanchor(wrapped, reading);
  Vec3 estimate = localize(anchored_, reading, config_.localization);
  if (!estimate.allFinite()) {
    anchored_ = wrapped;
    estimate = localize(anchored_, reading, config_.localization);
  }
  return estimate;
}

FollowerCommand PathFollower::tick(const TetherReading& reading, const ViewAngles& view,
                                   double dt) {
  if (!std::isfinite(reading.arc_length) || !std::isfinite(reading.elevation) ||
      !std::isfinite(reading.azimuth)) {
    return hold("the tether reading is not finite");
  }
  if (!std::isfinite(view.yaw) || !std::isfinite(view.gimbal_pitch)) {
    return hold("the view angles are not finite");
  }
  if (!std::isfinite(dt) || dt <= 0.0) {
    return hold("the time since the last tick is not finite and positive");
  }
  sync_stack(path_[status_.waypoint]);
  Vec3 estimate = locate(reading);
  if (!estimate.allFinite()) {
    return hold("the tether reading is negative");
  }
  ViewRateCommand view_command = view_control(view, estimate, view_target_, config_.view, limits_);
  const auto reached = [&] {
    return (estimate - path_[status_.waypoint].position).norm() <= config_.acceptance_radius &&
           (!config_.require_view_on_target || view_command.on_target);
  };
  while (!status_.finished && reached()) {
    if (status_.waypoint + 1 == path_.size()) {
      status_.finished = true;
      break;
    }
    ++status_.waypoint;
    if (sync_stack(path_[status_.waypoint])) {
      estimate = locate(reading);
      view_command = view_control(view, estimate, view_target_, config_.view, limits_);
    }
  }
  status_.holding = false;
  status_.hold_reason.clear();
  status_.estimate = estimate;
  status_.contact_count = stack_.contact_count();
  status_.contact_shift = (command_stack_.active().point - stack_.active().point).norm();
  status_.used_position_in_cone = false;
  return {tether_command(reading, dt), view_command};
}

TetherRateCommand PathFollower::tether_command(const TetherReading& reading, double dt) {
  const Vec3& target = path_[status_.waypoint].position;
  const Vec3& anchor = command_stack_.active().point;
  if (config_.primitive == PrimitiveKind::kVelocity && !status_.finished) {
    const TetherCoordinates effective = to_tether(status_.estimate - anchor);
    const VelocityCommand velocity =
        velocity_command(effective, status_.estimate, target, config_.velocity, limits_);
    if (!velocity.in_cone) {
      position_in_use_ = false;
      return scale_into_limits(sensed_rates(effective, velocity.rates, config_.localization),
                               limits_);
    }
    status_.used_position_in_cone = true;
  }
  if (!position_in_use_) {
    position_.reset();  // its last errors are from before a pause
  }
  position_in_use_ = true;
  // The loop closes in sensor space: the encoder measures arc length (Eq 5.18) and the angle
  // sensor the tangent, so the waypoint's chord becomes the arc and tangent it would produce.
  TetherCoordinates desired =
      sensed_of_free_segment(to_tether(target - anchor), config_.localization);
  desired.length += command_stack_.static_length();
  const TetherCoordinates measured{reading.arc_length, reading.elevation, reading.azimuth};
  return position_.update(desired, measured, dt);
}

}  // namespace tava
