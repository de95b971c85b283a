#include "tava/sim/tethered_uav_sim.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/sim_random.hpp"
#include "sim/sim_tether.hpp"
#include "tava/core/angles.hpp"
#include "tava/core/catenary.hpp"
#include "tava/core/tether_coordinates.hpp"
#include "tava/map/distance_field.hpp"
#include "tava/map/ray_cast.hpp"

namespace tava {

const char* to_string(SimEvent::Kind kind) {
  switch (kind) {
    case SimEvent::Kind::kCollision:
      return "collision";
    case SimEvent::Kind::kTetherAtMaxLength:
      return "tether_at_max_length";
    case SimEvent::Kind::kForbiddenContact:
      return "forbidden_contact";
    case SimEvent::Kind::kContactFormed:
      return "contact_formed";
    case SimEvent::Kind::kContactReleased:
      return "contact_released";
    case SimEvent::Kind::kTakeOffDone:
      return "take_off_done";
    case SimEvent::Kind::kLanded:
      return "landed";
  }
  return "unknown";
}

namespace {

// Streams split from the seed: the disturbance's and the sensors' draws stay apart, so more
// or fewer telemetry samples do not change the flight.
constexpr std::uint64_t kDisturbanceStream = 0;
constexpr std::uint64_t kNoiseStream = 1;
// The tether may wrap this many edges in one physics step (a few millimetres of flight).
constexpr int kMaxWrapsPerStep = 4;
// Bisection steps when the reel's length pulls the UAV back along its free segment.
constexpr int kLengthBisections = 60;
// Relative rounding allowed in telemetry_period / time_step being a whole number.
constexpr double kWholeStepsTolerance = 1e-9;

void require(bool condition, const char* what) {
  if (!condition) {
    throw std::invalid_argument(std::string("TetheredUavSim: ") + what);
  }
}

void validate(double uav_radius, double max_tether_length, const RateLimits& limits,
              const SimConfig& config) {
  require(uav_radius >= 0.0 && std::isfinite(uav_radius), "uav_radius must be finite and >= 0");
  require(max_tether_length > 0.0 && std::isfinite(max_tether_length),
          "max_tether_length must be finite and positive");
  require(limits.length >= 0.0 && limits.elevation >= 0.0 && limits.azimuth >= 0.0 &&
              limits.yaw >= 0.0 && limits.gimbal >= 0.0,
          "rate limits must be >= 0");
  require(config.time_step > 0.0 && std::isfinite(config.time_step), "time_step must be > 0");
  require(config.telemetry_period >= config.time_step && std::isfinite(config.telemetry_period),
          "telemetry_period must be finite and at least one time_step");
  const double steps = config.telemetry_period / config.time_step;
  require(std::abs(steps - std::round(steps)) <= kWholeStepsTolerance * steps,
          "telemetry_period must be a whole number of time_steps");
  require(config.response_time >= 0.0, "response_time must be >= 0");
  require(config.tether_density >= 0.0 && std::isfinite(config.tether_density),
          "tether_density must be >= 0");
  require(config.uav_weight > 0.0, "uav_weight must be > 0");
  require(config.horizontal_tension > 0.0 && std::isfinite(config.horizontal_tension),
          "horizontal_tension must be > 0");
  require(config.length_noise >= 0.0 && config.angle_noise >= 0.0 && config.attitude_noise >= 0.0,
          "noise levels must be >= 0");
  require(config.take_off_height > 0.0, "take_off_height must be > 0");
  require(config.climb_speed > 0.0, "climb_speed must be > 0");
  require(config.contact_offset > 0.0, "contact_offset must be > 0");
  require(config.anchor_clearance >= 0.0, "anchor_clearance must be >= 0");
  require(config.slip_speed >= 0.0, "slip_speed must be >= 0");
  require(config.min_free_length >= 0.0, "min_free_length must be >= 0");
  require(config.min_wrap_time >= 0.0, "min_wrap_time must be >= 0");
  require(config.max_length_release >= 0.0, "max_length_release must be >= 0");
  require(config.gimbal_min_pitch <= config.gimbal_max_pitch,
          "gimbal_min_pitch must not exceed gimbal_max_pitch");
}

HoverDisturbanceConfig disturbance_config(const SimConfig& config) {
  HoverDisturbanceConfig disturbance;
  disturbance.wander = config.hover_wander;
  disturbance.wander_time = config.wander_time;
  disturbance.wander_smoothing = config.wander_smoothing;
  disturbance.gust_rate = config.gust_rate;
  disturbance.gust_strength = config.gust_strength;
  disturbance.gust_duration = config.gust_duration;
  return disturbance;
}

sim_detail::TetherGeometryConfig geometry_config(const SimConfig& config) {
  sim_detail::TetherGeometryConfig geometry;
  geometry.contact_offset = config.contact_offset;
  geometry.anchor_clearance = config.anchor_clearance;
  return geometry;
}

bool centre_is_free(const VoxelMap& map, const Vec3& point) {
  const std::optional<Index3> voxel = map.geometry().voxel_containing(point);
  return !voxel || !map.occupied(*voxel);
}

// One first-order lag step of a rate toward its command.
double lag(double rate, double command, double gain) { return rate + (command - rate) * gain; }

}  // namespace

TetheredUavSim::TetheredUavSim(const VoxelMap& map, const Vec3& reel, double uav_radius,
                               double max_tether_length, const RateLimits& limits,
                               const SimConfig& config)
    : map_(map),
      reel_(reel),
      uav_radius_(uav_radius),
      max_tether_length_(max_tether_length),
      limits_(limits),
      config_(config),
      catenary_parameter_(catenary_parameter(config.horizontal_tension, config.tether_density)),
      steps_per_telemetry_(1),
      disturbance_(disturbance_config(config),
                   sim_detail::split_seed(config.seed, kDisturbanceStream)),
      noise_rng_(sim_detail::split_seed(config.seed, kNoiseStream)) {
  require(reel.allFinite(), "the reel must be finite");
  validate(uav_radius, max_tether_length, limits, config);
  steps_per_telemetry_ =
      std::max(1, static_cast<int>(std::lround(config.telemetry_period / config.time_step)));
  if (map.geometry().voxel_count() > 0) {
    distance_ = compute_distance_field(map);
  }
  position_ = reel_;
  hold_ = reel_;
  last_clear_ = reel_;
}

void TetheredUavSim::advance() {
  for (int step = 0; step < steps_per_telemetry_; ++step) {
    step_physics();
  }
  latest_ = sense();
}

void TetheredUavSim::send(const VehicleCommand& command) {
  check_command(command, limits_);
  if (state_ == FlightState::kFlying) {
    command_ = command;
  }
}

void TetheredUavSim::take_off() {
  if (state_ != FlightState::kPerched) {
    return;
  }
  state_ = FlightState::kTakingOff;
  hold_ = reel_;
  command_ = {};
  rates_ = {};
}

void TetheredUavSim::land() {
  if (state_ != FlightState::kFlying && state_ != FlightState::kTakingOff) {
    return;
  }
  state_ = FlightState::kLanding;
  command_ = {};
  rates_ = {};
}

void TetheredUavSim::motor_stop() {
  if (state_ == FlightState::kMotorsStopped) {
    return;
  }
  const bool perched = state_ == FlightState::kPerched;
  state_ = FlightState::kMotorsStopped;
  command_ = {};
  rates_ = {};
  hold_ = position_;
  fall_speed_ = 0.0;
  rest_height_ = position_.z();
  if (!perched) {
    // It drops onto whatever lies below; over nothing (the map's outside), to the reel's height.
    const RayHit below =
        cast_ray(map_, position_, -Vec3::UnitZ(), std::numeric_limits<double>::infinity());
    rest_height_ = below.hit ? below.point.z() + uav_radius_ + config_.contact_offset : reel_.z();
    rest_height_ = std::min(rest_height_, position_.z());
  }
}

std::vector<Vec3> TetheredUavSim::tether_polyline() const {
  std::vector<Vec3> polyline;
  polyline.reserve(contacts_.size() + 2);
  polyline.push_back(reel_);
  for (const SimContact& contact : contacts_) {
    polyline.push_back(contact.point);
  }
  polyline.push_back(position_);
  return polyline;
}

double TetheredUavSim::tether_arc_length() const {
  return static_length() +
         catenary_span(active_anchor(), position_, catenary_parameter_).arc_length;
}

const Vec3& TetheredUavSim::active_anchor() const {
  return contacts_.empty() ? reel_ : contacts_.back().point;
}

double TetheredUavSim::static_length() const {
  double length = 0.0;
  const Vec3* previous = &reel_;
  for (const SimContact& contact : contacts_) {
    length += (contact.point - *previous).norm();
    previous = &contact.point;
  }
  return length;
}

double TetheredUavSim::disturbance_weight() const {
  switch (state_) {
    case FlightState::kFlying:
      return 1.0;
    case FlightState::kTakingOff:
      return std::clamp((hold_.z() - reel_.z()) / config_.take_off_height, 0.0, 1.0);
    case FlightState::kLanding:
      return std::clamp(
          (static_length() + (hold_ - active_anchor()).norm()) / config_.take_off_height, 0.0, 1.0);
    case FlightState::kPerched:
    case FlightState::kMotorsStopped:
      return 0.0;
  }
  return 0.0;
}

void TetheredUavSim::step_physics() {
  ++steps_;
  time_ = static_cast<double>(steps_) * config_.time_step;
  const Vec3 offset = disturbance_.step(config_.time_step);
  switch (state_) {
    case FlightState::kPerched:
      break;
    case FlightState::kTakingOff:
      step_taking_off(offset);
      break;
    case FlightState::kFlying:
      step_flying(offset);
      break;
    case FlightState::kLanding:
      step_landing(offset);
      break;
    case FlightState::kMotorsStopped:
      step_falling();
      break;
  }
}

void TetheredUavSim::step_taking_off(const Vec3& offset) {
  const double hover_height = reel_.z() + config_.take_off_height;
  hold_ = Vec3(reel_.x(), reel_.y(),
               std::min(hover_height, hold_.z() + config_.climb_speed * config_.time_step));
  move_uav(hold_ + disturbance_weight() * offset);
  if (hold_.z() >= hover_height && state_ == FlightState::kTakingOff) {
    state_ = FlightState::kFlying;
    record(SimEvent::Kind::kTakeOffDone, position_);
  }
}

void TetheredUavSim::step_flying(const Vec3& offset) {
  const double dt = config_.time_step;
  const double gain = config_.response_time > 0.0 ? -std::expm1(-dt / config_.response_time) : 1.0;
  rates_.length_rate = lag(rates_.length_rate, command_.length_rate, gain);
  rates_.elevation_rate = lag(rates_.elevation_rate, command_.elevation_rate, gain);
  rates_.azimuth_rate = lag(rates_.azimuth_rate, command_.azimuth_rate, gain);
  rates_.yaw_rate = lag(rates_.yaw_rate, command_.yaw_rate, gain);
  rates_.gimbal_rate = lag(rates_.gimbal_rate, command_.gimbal_rate, gain);

  // The onboard tether controller holds the free segment taut and moves the UAV in tether
  // coordinates about the active anchor: v = J(L, theta, phi) (L', theta', phi').
  const TetherCoordinates chord = to_tether(position_ - active_anchor());
  double length_rate = rates_.length_rate;
  if (chord.length <= config_.min_free_length && length_rate < 0.0) {
    length_rate = 0.0;
  }
  const Vec3 velocity =
      tether_jacobian(chord) * Vec3(length_rate, rates_.elevation_rate, rates_.azimuth_rate);
  hold_ += velocity * dt;
  yaw_ = wrap_angle(yaw_ + rates_.yaw_rate * dt);
  gimbal_pitch_ = std::clamp(gimbal_pitch_ + rates_.gimbal_rate * dt, config_.gimbal_min_pitch,
                             config_.gimbal_max_pitch);
  move_uav(hold_ + offset);
}

void TetheredUavSim::step_landing(const Vec3& offset) {
  // Reeling in: the UAV follows its tether back, contact by contact, to the reel.
  double remaining = config_.climb_speed * config_.time_step;
  for (;;) {
    const Vec3 to_anchor = active_anchor() - hold_;
    const double distance = to_anchor.norm();
    if (distance > remaining) {
      hold_ += to_anchor * (remaining / distance);
      break;
    }
    hold_ = active_anchor();
    remaining -= distance;
    if (contacts_.empty()) {
      state_ = FlightState::kPerched;
      position_ = reel_;
      hold_ = reel_;
      last_clear_ = reel_;
      in_collision_ = false;
      at_max_length_ = false;
      record(SimEvent::Kind::kLanded, position_);
      return;
    }
    last_clear_ = hold_;
    pop_contact();
  }
  move_uav(hold_ + disturbance_weight() * offset);
}

void TetheredUavSim::step_falling() {
  if (hold_.z() > rest_height_) {
    fall_speed_ += kStandardGravity * config_.time_step;
    hold_.z() = std::max(rest_height_, hold_.z() - fall_speed_ * config_.time_step);
    if (hold_.z() <= rest_height_) {
      fall_speed_ = 0.0;
    }
  }
  move_uav(hold_);
}

void TetheredUavSim::move_uav(const Vec3& target) {
  Vec3 uav = target;
  // Inside an obstacle (a collision under way) the tether's topology is left as it was.
  if (centre_is_free(map_, uav)) {
    update_tether(uav);
  }
  if (config_.contact_slip) {
    slip_contacts(uav);
  }
  uav = hold_within_length(uav);
  hold_ += uav - target;
  position_ = uav;
  check_collision();
}

void TetheredUavSim::update_tether(const Vec3& uav) {
  const double clearance = config_.anchor_clearance;
  // Unwrap: the bend at the top contact has straightened and the anchor below sees the UAV.
  while (!contacts_.empty()) {
    const Vec3& contact = contacts_.back().point;
    const Vec3& below = contacts_.size() > 1 ? contacts_[contacts_.size() - 2].point : reel_;
    // Hysteresis: the bend must open past release_angle, so a UAV wandering across the wrap
    // line does not wrap and unwrap at every step (friction holds a real tether there too).
    const double straightened =
        -std::sin(config_.release_angle) * (contact - below).norm() * (uav - contact).norm();
    if (time_ - frames_.back().formed_at < config_.min_wrap_time ||
        sim_detail::bend_side(below, contact, uav, frames_.back().bend) >= straightened ||
        !sim_detail::sight_from_anchor(map_, below, uav, clearance)) {
      break;
    }
    record(SimEvent::Kind::kContactReleased, uav, contacts_.back().object);
    pop_contact();
    last_clear_ = uav;
  }
  // Wrap: the free segment would cut through an obstacle.
  const sim_detail::TetherGeometryConfig geometry = geometry_config(config_);
  for (int wraps = 0; wraps < kMaxWrapsPerStep; ++wraps) {
    const Vec3 anchor = active_anchor();
    if (sim_detail::sight_from_anchor(map_, anchor, uav, clearance)) {
      last_clear_ = uav;
      return;
    }
    const std::optional<sim_detail::Wrap> wrap =
        sim_detail::find_wrap(map_, anchor, last_clear_, uav, geometry);
    if (!wrap) {
      return;  // no admissible contact: the segment stays as it is until one appears
    }
    contacts_.push_back({wrap->contact, wrap->object});
    frames_.push_back({wrap->bend, wrap->edge_axis, wrap->edge_low, wrap->edge_high, time_});
    record(SimEvent::Kind::kContactFormed, uav, wrap->object);
    if (wrap->object != kFreeSpace && !map_.object(wrap->object).tether_contact_allowed) {
      record(SimEvent::Kind::kForbiddenContact, uav, wrap->object);
    }
    last_clear_ = wrap->grazing_end;
  }
}

void TetheredUavSim::slip_contacts(const Vec3& uav) {
  const double largest_move = config_.slip_speed * config_.time_step;
  for (std::size_t index = 0; index < contacts_.size(); ++index) {
    const ContactFrame& frame = frames_[index];
    if (frame.edge_axis < 0) {
      continue;
    }
    const double low = frame.edge_low + config_.contact_offset;
    const double high = frame.edge_high - config_.contact_offset;
    if (low > high) {
      continue;
    }
    Vec3& contact = contacts_[index].point;
    const Vec3& below = index == 0 ? reel_ : contacts_[index - 1].point;
    const Vec3& above = index + 1 < contacts_.size() ? contacts_[index + 1].point : uav;
    const double target = std::clamp(
        sim_detail::shortest_along_axis(below, contact, above, frame.edge_axis), low, high);
    const double current = contact[frame.edge_axis];
    contact[frame.edge_axis] = current + std::clamp(target - current, -largest_move, largest_move);
  }
}

Vec3 TetheredUavSim::hold_within_length(const Vec3& uav) {
  const Vec3& anchor = active_anchor();
  const double free_allowed = max_tether_length_ - static_length();
  const auto free_arc = [&](const Vec3& end) {
    return catenary_span(anchor, end, catenary_parameter_).arc_length;
  };
  const double needed = free_arc(uav);
  if (needed <= free_allowed) {
    if (needed < free_allowed - config_.max_length_release) {
      at_max_length_ = false;
    }
    return uav;
  }
  if (!at_max_length_) {
    at_max_length_ = true;
    record(SimEvent::Kind::kTetherAtMaxLength, uav);
  }
  if (free_allowed <= 0.0) {
    return anchor;
  }
  // Back along the chord to where the free arc is what the reel still holds (the arc grows
  // with the chord at a fixed direction).
  double low = 0.0;
  double high = 1.0;
  for (int iteration = 0; iteration < kLengthBisections; ++iteration) {
    const double middle = 0.5 * (low + high);
    (free_arc(anchor + (uav - anchor) * middle) <= free_allowed ? low : high) = middle;
  }
  return anchor + (uav - anchor) * low;
}

void TetheredUavSim::check_collision() {
  const bool near_platform =
      state_ == FlightState::kPerched ||
      ((state_ == FlightState::kTakingOff || state_ == FlightState::kLanding) &&
       (position_ - reel_).norm() < config_.take_off_height);
  // Take-off and landing touch the platform's surroundings by design; they do not count.
  const ObjectId object =
      near_platform ? kFreeSpace : nearest_obstacle(position_, uav_radius_).object;
  if (object != kFreeSpace && !in_collision_) {
    record(SimEvent::Kind::kCollision, position_, object);
  }
  in_collision_ = object != kFreeSpace;
}

TetheredUavSim::NearestObstacle TetheredUavSim::nearest_obstacle(const Vec3& centre,
                                                                 double within) const {
  NearestObstacle nearest{kFreeSpace, within};
  const GridGeometry& grid = map_.geometry();
  if (grid.voxel_count() == 0) {
    return nearest;
  }
  const double resolution = grid.resolution;
  const Vec3 relative = (centre - grid.origin) / resolution;
  Index3 closest_voxel;
  for (int axis = 0; axis < 3; ++axis) {
    closest_voxel[axis] = static_cast<int>(
        std::clamp(std::floor(relative[axis]), 0.0, static_cast<double>(grid.dims[axis] - 1)));
  }
  // Every occupied cube is at least (its centre's distance from the nearest voxel's centre)
  // - (the UAV's distance from that centre) - (half the cube's diagonal) away.
  const double half_diagonal = 0.5 * std::sqrt(3.0) * resolution;
  const double lower_bound = static_cast<double>(distance_.at(closest_voxel)) -
                             (centre - grid.center(closest_voxel)).norm() - half_diagonal;
  if (lower_bound > within) {
    return nearest;
  }
  Index3 low;
  Index3 high;
  for (int axis = 0; axis < 3; ++axis) {
    const double last = static_cast<double>(grid.dims[axis] - 1);
    low[axis] =
        static_cast<int>(std::clamp(std::floor(relative[axis] - within / resolution), 0.0, last));
    high[axis] =
        static_cast<int>(std::clamp(std::floor(relative[axis] + within / resolution), 0.0, last));
  }
  // The exact point-cube distance; the nearest cube names the object.
  double nearest_squared = within * within;
  for (int i = low.x(); i <= high.x(); ++i) {
    for (int j = low.y(); j <= high.y(); ++j) {
      for (int k = low.z(); k <= high.z(); ++k) {
        const ObjectId object = map_.object_at(grid.index(i, j, k));
        if (object == kFreeSpace) {
          continue;
        }
        const Vec3 cube_low = grid.origin + Vec3(i, j, k) * resolution;
        double squared = 0.0;
        for (int axis = 0; axis < 3; ++axis) {
          const double outside = std::max(
              {cube_low[axis] - centre[axis], 0.0, centre[axis] - (cube_low[axis] + resolution)});
          squared += outside * outside;
        }
        if (squared < nearest_squared) {
          nearest_squared = squared;
          nearest.object = object;
        }
      }
    }
  }
  if (nearest.object != kFreeSpace) {
    nearest.distance = std::sqrt(nearest_squared);
  }
  return nearest;
}

double TetheredUavSim::obstacle_distance(double within) const {
  return nearest_obstacle(position_, within).distance;
}

void TetheredUavSim::pop_contact() {
  contacts_.pop_back();
  frames_.pop_back();
}

void TetheredUavSim::record(SimEvent::Kind kind, const Vec3& position, ObjectId object) {
  SimEvent event;
  event.kind = kind;
  event.time = time_;
  event.position = position;
  if (object != kFreeSpace) {
    event.object = map_.object(object).name;
  }
  events_.push_back(std::move(event));
}

Telemetry TetheredUavSim::sense() {
  using sim_detail::standard_normal;
  Telemetry telemetry;
  telemetry.time = time_;
  telemetry.state = state_;
  telemetry.gimbal_pitch = gimbal_pitch_;

  const Vec3& anchor = active_anchor();
  const Vec3 chord = position_ - anchor;
  const CatenarySpan span = catenary_span(anchor, position_, catenary_parameter_);
  telemetry.arc_length = std::max(
      0.0, static_length() + span.arc_length + config_.length_noise * standard_normal(noise_rng_));
  telemetry.elevation = span.far_elevation + config_.angle_noise * standard_normal(noise_rng_);
  const double azimuth =
      (chord.x() == 0.0 && chord.y() == 0.0) ? 0.0 : std::atan2(chord.y(), chord.x());
  telemetry.azimuth = wrap_angle(azimuth + config_.angle_noise * standard_normal(noise_rng_));

  // Attitude: yaw, then the lean that balances the tether's pull ([Xiao2018loc: the free-body
  // diagram for tension]). The tether pulls the UAV back toward its anchor with the horizontal
  // tension H and down with H times the slope at the UAV end (at most the free segment's weight),
  // so the thrust leans away from the anchor: F = H h + (G + vertical pull) z, h the horizontal
  // unit away from it.
  Vec3 thrust(0.0, 0.0, config_.uav_weight);
  const bool airborne = state_ == FlightState::kTakingOff || state_ == FlightState::kFlying ||
                        state_ == FlightState::kLanding;
  if (airborne && span.horizontal_span > 0.0) {
    const double weight = config_.tether_density * kStandardGravity * span.arc_length;
    const double pull = std::clamp(config_.horizontal_tension * span.far_slope, -weight, weight);
    const Vec3 away = Vec3(chord.x(), chord.y(), 0.0) / span.horizontal_span;
    thrust += config_.horizontal_tension * away + pull * Vec3::UnitZ();
  }
  const Eigen::Quaterniond lean = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), thrust);
  Vec3 noise;
  for (int axis = 0; axis < 3; ++axis) {
    noise[axis] = config_.attitude_noise * standard_normal(noise_rng_);
  }
  const double noise_angle = noise.norm();
  const Eigen::Quaterniond wobble =
      noise_angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(noise_angle, noise / noise_angle))
                        : Eigen::Quaterniond::Identity();
  telemetry.attitude =
      (wobble * lean * Eigen::Quaterniond(Eigen::AngleAxisd(yaw_, Vec3::UnitZ()))).normalized();
  return telemetry;
}

}  // namespace tava
