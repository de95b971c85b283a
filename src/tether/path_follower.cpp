#include "tava/tether/path_follower.hpp"

#include <Eigen/Geometry>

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
// Time step of the central differences that turn chord rates into sensor rates, seconds: at
// the rate limits (about 1 m/s) the chord moves 0.1 mm, where the models are smooth.
constexpr double kRateDifferenceStep = 1e-4;
// Below this |(contact - below) x (next - contact)|, in square metres, a planned contact does
// not bend the tether enough to tell its sides apart.
constexpr double kParallelBend = 1e-9;
// Below this sine squared of the angle between them, a line and an edge count as parallel.
constexpr double kParallelLines = 1e-12;
// How far beyond its ends an edge still counts as wrapped by a line passing it, metres: the
// edges come from voxels, the tether has a thickness.
constexpr double kEdgeExtentSlack = 0.05;
// A contact wrapped last tick is released only this much farther beyond the ends (hysteresis).
constexpr double kReleaseExtentSlack = 2.0 * kEdgeExtentSlack;
// The free length the direction of the free segment is read at when the reading is shorter
// than the stack's static length (the two-ended model's chord direction depends on it), m.
constexpr double kMinFreeLength = 1e-3;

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
// the sensors measure (arc length, tangent angles). Chord rates become sensor rates as the
// directional derivative of the model's chord-to-sensor map along them (central differences
// over a short time step); the azimuth is not corrected. The straight model maps rates to
// themselves.
TetherRateCommand sensed_rates(const TetherCoordinates& chord, const TetherRateCommand& rates,
                               LocalizationModel model, double catenary_parameter) {
  if (model == LocalizationModel::kStraight) {
    return rates;
  }
  const auto moved = [&](double time) {
    return sensed_of_free_segment({chord.length + rates.length_rate * time,
                                   chord.elevation + rates.elevation_rate * time, chord.azimuth},
                                  model, catenary_parameter);
  };
  const TetherCoordinates later = moved(kRateDifferenceStep);
  const TetherCoordinates earlier = moved(-kRateDifferenceStep);
  return {(later.length - earlier.length) / (2.0 * kRateDifferenceStep),
          (later.elevation - earlier.elevation) / (2.0 * kRateDifferenceStep), rates.azimuth_rate};
}

// The unit normal of the plane the tether sweeps across as it wraps a contact, oriented so
// that `wrapped_side` (a direction from `below`) points into it: the plane through the anchor
// below and the contact's edge where the edge is known (then the answer does not depend on
// where along the edge the contact sits, nor, for a vertical edge, on the sag), else through
// the anchor below and the contact, square to the plane of the bend toward `wrapped_side`.
// Zero where the sides cannot be told apart.
Vec3 sweep_plane_normal(const std::optional<ContactEdge>& edge, const Vec3& below,
                        const Vec3& contact, const Vec3& wrapped_side) {
  Vec3 normal = Vec3::Zero();
  if (edge) {
    normal = (edge->high - edge->low).cross(edge->low - below);
  }
  if (!(normal.norm() > kParallelBend)) {
    const Vec3 incoming = contact - below;
    normal = incoming.cross(wrapped_side).cross(incoming);
  }
  if (!(normal.norm() > kParallelBend)) {
    return Vec3::Zero();
  }
  normal.normalize();
  return wrapped_side.dot(normal) >= 0.0 ? normal : -normal;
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
      last_wrapped_(stack_),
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
  candidate_stacks_.resize(path_.size());
  edges_.resize(path_.size());
  wrap_sides_.resize(path_.size());
  for (std::size_t index = 0; index < path_.size(); ++index) {
    const std::vector<ContactPoint>& planned = path_[index].stack;
    std::vector<ContactPoint>& candidates = candidate_stacks_[index];
    candidates = planned;
    std::optional<WanderContact> wander;
    if (config_.wander_contact && config_.check_wrap_side) {
      wander = config_.wander_contact(path_[index]);
    }
    if (wander) {
      const ContactPoint& below = planned.back();
      const double segment = (wander->point - below.point).norm();
      candidates.push_back({wander->point, wander->object, segment, below.static_length + segment});
    }
    edges_[index].resize(candidates.size());
    for (std::size_t entry = 1; entry < candidates.size() && config_.contact_feedback.edge;
         ++entry) {
      edges_[index][entry] = config_.contact_feedback.edge(candidates[entry]);
    }
    wrap_sides_[index].assign(candidates.size(), Vec3::Zero());
    for (std::size_t entry = 1; entry < planned.size(); ++entry) {
      const Vec3& below = planned[entry - 1].point;
      const Vec3& next =
          entry + 1 < planned.size() ? planned[entry + 1].point : path_[index].position;
      // Toward where the plan goes on from the contact.
      wrap_sides_[index][entry] =
          sweep_plane_normal(edges_[index][entry], below, planned[entry].point, next - below);
    }
    if (wander) {
      // The plan does not bend there: the wrapped side is the one the wander reaches.
      wrap_sides_[index].back() = sweep_plane_normal(edges_[index].back(), planned.back().point,
                                                     wander->point, wander->toward_wrap);
    }
  }
  sync_stack(path_.front());
  anchored_ = stack_;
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

ContactStack PathFollower::reanchor(const ContactStack& base, std::size_t source,
                                    const TetherReading& reading) const {
  const std::vector<std::optional<ContactEdge>>& edges = edges_[source];
  const std::vector<ContactPoint>& entries = base.entries();
  bool any_edge = false;
  for (std::size_t index = 1; index < entries.size() && index < edges.size(); ++index) {
    any_edge = any_edge || edges[index].has_value();
  }
  if (!any_edge || config_.contact_feedback.max_sweeps == 0) {
    return base;
  }
  // The direction of the free segment's chord from the sensed angles and, for the two-ended
  // model, the free length on the base stack.
  const double free_length = std::max(reading.arc_length - base.static_length(), kMinFreeLength);
  const Vec3 outgoing =
      to_cartesian(chord_of_free_segment({free_length, reading.elevation, reading.azimuth},
                                         config_.localization, reading.catenary_parameter))
          .normalized();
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

PathFollower::Candidates PathFollower::candidates() const {
  const std::size_t current = status_.waypoint;
  const std::vector<ContactPoint>& now = candidate_stacks_[current];
  if (!config_.check_wrap_side) {
    return {current, now.size()};  // without the side test, nothing could tell a release
  }
  // After planned pops the tether may still wrap what it wrapped, however many waypoints ago
  // the plan let it go, and may wrap it again: while the current stack is a prefix of the
  // deepest stack the tether has wrapped since the plan last diverged, that stack is the
  // candidate, and the side test decides.
  const std::vector<ContactPoint>& kept = candidate_stacks_[kept_source_];
  if (kept_count_ + 1 <= now.size()) {
    return {current, now.size()};
  }
  for (std::size_t entry = 1; entry < now.size(); ++entry) {
    if (!same_contact(now[entry], kept[entry])) {
      return {current, now.size()};
    }
  }
  return {kept_source_, kept_count_ + 1};
}

bool PathFollower::wraps(const Candidates& candidates, std::size_t top,
                         const TetherReading& reading) const {
  const std::vector<ContactPoint>& entries = candidate_stacks_[candidates.source];
  const Vec3& below = entries[top - 1].point;
  // The UAV where it would be were the tether not wrapped here: the sensed direction with the
  // free length from the anchor below (only this reading is right when the answer is no).
  const double free_length =
      std::max(reading.arc_length - entries[top - 1].static_length, kMinFreeLength);
  const Vec3 unwrapped =
      below + to_cartesian(chord_of_free_segment({free_length, reading.elevation, reading.azimuth},
                                                 config_.localization, reading.catenary_parameter));
  const Vec3 outgoing = (unwrapped - below).normalized();
  // A contact the tether wrapped last tick releases only once the bend has opened past
  // straight by release_side (the tether's own hysteresis); a new one wraps at straight.
  const bool was_wrapped = top <= last_wrapped_.contact_count() &&
                           same_contact(last_wrapped_.entries()[top], entries[top]);
  const double threshold = was_wrapped ? config_.release_side : config_.unwrapped_side;
  if (outgoing.dot(wrap_sides_[candidates.source][top]) < -threshold) {
    return false;
  }
  // On the wrapped side of the plane, but the tether touches the edge only if the straight
  // line from the anchor below passes the edge within its extent, and before the UAV. A
  // wrapped one too: that line runs parallel to the free segment, so where it passes the edge
  // is where the contact settles (the incoming segment makes the outgoing one's angle with
  // the edge); beyond an end the tether slides off it (over a column's top), and with the UAV
  // back short of the edge the tether runs straight from the anchor below.
  const std::optional<ContactEdge>& edge = edges_[candidates.source][top];
  if (!edge) {
    return true;
  }
  const Vec3 along = edge->high - edge->low;
  const Vec3 line = unwrapped - below;
  const Vec3 between = below - edge->low;
  const double a = line.dot(line);
  const double b = line.dot(along);
  const double c = along.dot(along);
  const double d = line.dot(between);
  const double e = along.dot(between);
  const double denominator = a * c - b * b;
  if (!(denominator > kParallelLines * a * c)) {
    return true;  // the line runs along the edge: no better answer than the side
  }
  const double on_line = (b * e - c * d) / denominator;
  const double on_edge = (a * e - b * d) / denominator;
  const double metres = was_wrapped ? kReleaseExtentSlack : kEdgeExtentSlack;
  const double slack = metres / std::sqrt(c);
  return on_line > 0.0 && on_line <= 1.0 + metres / std::sqrt(a) && on_edge >= -slack &&
         on_edge <= 1.0 + slack;
}

ContactStack PathFollower::wrapped_prefix(const Candidates& candidates,
                                          const TetherReading& reading) const {
  const std::vector<ContactPoint>& entries = candidate_stacks_[candidates.source];
  ContactStack wrapped(stack_.reel());
  for (std::size_t entry = 1; entry < candidates.count; ++entry) {
    if (entries[entry].static_length > reading.arc_length + kFreeLengthTolerance) {
      break;  // the reading cannot reach this contact
    }
    wrapped.push(entries[entry].point, entries[entry].object);
  }
  if (!config_.check_wrap_side) {
    return wrapped;
  }
  // The tether wraps the top contact only if the UAV is on the wrapped side of the plane it
  // sweeps across (wrap_sides_); on the other side it still runs straight from the anchor
  // below (not wrapped yet, or released). No map is needed.
  while (wrapped.contact_count() > 0 && !wraps(candidates, wrapped.contact_count(), reading)) {
    wrapped.pop();
  }
  return wrapped;
}

Vec3 PathFollower::locate(const TetherReading& reading) {
  const Candidates candidates = this->candidates();
  const std::size_t source = candidates.source;
  const ContactStack wrapped = wrapped_prefix(candidates, reading);
  anchored_ = reanchor(wrapped, source, reading);
  Vec3 estimate = localize(anchored_, reading, config_.localization);
  if (!estimate.allFinite() && wrapped.contact_count() > 0) {
    anchored_ = wrapped;  // the plan's contacts, should the moved ones not fit the reading
    estimate = localize(anchored_, reading, config_.localization);
  }
  // The loops fly about the tether as it is: their angles refer to its active anchor, so they
  // restart when that changes.
  if (anchored_.contact_count() != wrapped_count_) {
    position_.reset();
  }
  wrapped_count_ = anchored_.contact_count();
  last_wrapped_ = wrapped;
  // The deepest stack wrapped since the plan last diverged stays a candidate.
  if (source == kept_source_) {
    kept_count_ = std::max(kept_count_, wrapped.contact_count());
  } else {
    kept_source_ = source;
    kept_count_ = wrapped.contact_count();
  }
  status_.contact_shift = (anchored_.active().point - wrapped.active().point).norm();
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
  status_.wrapped_count = anchored_.contact_count();
  status_.used_position_in_cone = false;
  return {tether_command(reading, dt), view_command};
}

TetherRateCommand PathFollower::tether_command(const TetherReading& reading, double dt) {
  const Vec3& target = path_[status_.waypoint].position;
  const Vec3& anchor = anchored_.active().point;
  if (config_.primitive == PrimitiveKind::kVelocity && !status_.finished) {
    const TetherCoordinates effective = to_tether(status_.estimate - anchor);
    const VelocityCommand velocity =
        velocity_command(effective, status_.estimate, target, config_.velocity, limits_);
    if (!velocity.in_cone) {
      position_in_use_ = false;
      return scale_into_limits(
          sensed_rates(effective, velocity.rates, config_.localization, reading.catenary_parameter),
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
  TetherCoordinates desired = sensed_of_free_segment(
      to_tether(target - anchor), config_.localization, reading.catenary_parameter);
  desired.length += anchored_.static_length();
  const TetherCoordinates measured{reading.arc_length, reading.elevation, reading.azimuth};
  return position_.update(desired, measured, dt);
}

}  // namespace tava
