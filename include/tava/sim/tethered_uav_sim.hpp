// The simulated tethered UAV: fixed-step, deterministic for a seed, much faster than real time.
//
// The vehicle answers rate commands through a first-order lag and its rate clamps, and wanders
// in hover under a disturbance (an Ornstein-Uhlenbeck offset) and optional gusts. The tether
// is simulated on its own, not with the planner's contact model: a taut polyline from the reel
// that wraps an obstacle edge when the free segment would cut through the obstacle, unwraps
// when the bend at a contact straightens, optionally lets a contact slip along its edge, and
// whose free segment sags as a catenary through its two ends under its weight, so the sensed
// tangent angles and arc length carry the errors the papers describe. Events: the UAV's sphere
// touching an obstacle, the tether at the reel's length, a contact on a forbidden object.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "tava/core/rate_limits.hpp"
#include "tava/map/scalar_field.hpp"
#include "tava/map/voxel_map.hpp"
#include "tava/sim/hover_disturbance.hpp"
#include "tava/vehicle/tethered_vehicle.hpp"

namespace tava {

struct SimConfig {
  std::uint64_t seed = 1;            // every random draw comes from this
  double time_step = 0.005;          // physics step, seconds
  double telemetry_period = 0.05;    // 20 Hz telemetry and control, seconds
  double response_time = 0.3;        // first-order lag of the rate response, seconds
  double hover_wander = 0.1;         // per-axis std. dev. of the hover disturbance, metres
  double wander_time = 1.5;          // correlation time of the hover disturbance, seconds
  double wander_smoothing = 0.5;     // low-pass of the wander (a body, not a random walk), s
  double gust_rate = 0.0;            // gusts per second (Poisson); 0: none
  double gust_strength = 0.3;        // peak displacement of a gust, metres
  double gust_duration = 1.0;        // seconds
  double tether_density = 0.0061;    // kg/m ([Xiao2018loc: the catenary model])
  double uav_weight = 6.0;           // N ([Xiao2018loc: the free-body diagram for tension])
  double horizontal_tension = 0.19;  // N, horizontal tension of the free segment; calibrated
                                     // in docs/validation.md to the published straight-model
                                     // localization error
  bool contact_slip = true;          // contacts slide along their edge to shorten the tether
  double length_noise = 0.003;       // encoder noise, metres (about one tick)
  double angle_noise = 0.005;        // tether angle sensor noise, rad
  double attitude_noise = 0.002;     // rad
  double take_off_height = 1.0;      // hover point above the reel after take-off, metres
  double climb_speed = 0.3;          // take-off and landing speed, m/s
  double contact_offset = 0.003;     // a new contact sits this far outside the obstacle, metres
  double anchor_clearance = 0.01;    // a segment is not tested this close to its anchor, metres
  double slip_speed = 0.2;           // fastest a contact slides along its edge, m/s
  double min_free_length = 0.2;      // the tether controller does not reel the free segment in
                                     // below this in flight, metres
  double release_angle = 0.05;       // a contact releases once its bend has opened past
                                     // straight by this much, rad (about 3 degrees)
  double min_wrap_time = 0.5;        // and only after it has been wrapped this long, seconds:
                                     // a UAV hovering on the wrap line does not chatter
  double max_length_release = 0.05;  // an at-max-length episode ends once the tether is this
                                     // far below the reel's length, metres
  double gimbal_min_pitch = -1.5707963267948966;  // lowest gimbal pitch (straight down), rad
  double gimbal_max_pitch = 1.5707963267948966;   // highest gimbal pitch (straight up), rad
};

struct SimEvent {
  enum class Kind {
    kCollision,          // the UAV's sphere overlaps an obstacle (on entering the overlap)
    kTetherAtMaxLength,  // the tether needs more than the reel holds; the UAV is held back
    kForbiddenContact,   // the tether wraps an object that forbids contact
    kContactFormed,
    kContactReleased,
    kTakeOffDone,
    kLanded,
  };
  Kind kind = Kind::kCollision;
  double time = 0.0;
  Vec3 position = Vec3::Zero();  // the UAV's true position
  std::string object;            // the obstacle involved, when there is one
};
const char* to_string(SimEvent::Kind kind);

// A contact of the simulated tether: where it wraps, and what.
struct SimContact {
  Vec3 point = Vec3::Zero();
  ObjectId object = kFreeSpace;
};

// The states (docs/architecture.md, "Simulator"): send() checks every command but keeps it only
// in kFlying; take_off() acts only from kPerched and land() only from kFlying or kTakingOff,
// and both are ignored otherwise; after motor_stop() the UAV falls onto what lies below it.
class TetheredUavSim final : public SteppedVehicle {
 public:
  // `map` must outlive the simulator. The UAV starts perched on the reel. `uav_radius` is the
  // airframe's (what collides), not the planner's flight tolerance.
  TetheredUavSim(const VoxelMap& map, const Vec3& reel, double uav_radius, double max_tether_length,
                 const RateLimits& limits, const SimConfig& config);

  // Steps the physics by one telemetry period and senses a new sample.
  void advance() override;
  std::optional<Telemetry> latest_telemetry() const override { return latest_; }
  void send(const VehicleCommand& command) override;
  void take_off() override;
  void land() override;
  void motor_stop() override;
  const RateLimits& limits() const override { return limits_; }
  double telemetry_period() const override { return config_.telemetry_period; }

  double time() const override { return time_; }

  // Ground truth, for evaluation only: the executor never sees it.
  const Vec3& true_position() const { return position_; }
  const std::vector<SimContact>& tether_contacts() const { return contacts_; }
  std::vector<Vec3> tether_polyline() const;  // reel, contacts, UAV
  double tether_arc_length() const;           // true arc length, without encoder noise
  const std::vector<SimEvent>& events() const { return events_; }
  FlightState state() const { return state_; }
  // The true distance from the UAV's centre to the nearest obstacle, exact up to `within`
  // metres; `within` when nothing is nearer. A collision is this below the UAV's radius.
  double obstacle_distance(double within) const;

 private:
  // What the tether keeps about each contact besides its point (parallel to contacts_).
  struct ContactFrame {
    Vec3 bend = Vec3::Zero();  // (incoming x outgoing) points this way while wrapped
    int edge_axis = -1;        // the axis of the edge it may slide along; -1: it stays put
    double edge_low = 0.0;     // the edge's extent along that axis, world coordinates
    double edge_high = 0.0;
    double formed_at = 0.0;  // simulated time the contact formed, seconds
  };

  void step_physics();
  void step_taking_off(const Vec3& offset);
  void step_flying(const Vec3& offset);
  void step_landing(const Vec3& offset);
  void step_falling();
  // Puts the UAV at `target`: the tether wraps, unwraps and slips, the reel's length holds the
  // UAV back, collisions are recorded. The controller's hold point follows any pull-back.
  void move_uav(const Vec3& target);
  void update_tether(const Vec3& uav);
  void slip_contacts(const Vec3& uav);
  Vec3 hold_within_length(const Vec3& uav);
  void check_collision();
  struct NearestObstacle {
    ObjectId object;  // kFreeSpace when nothing lies within the distance asked for
    double distance;  // metres, from the centre to the object's nearest cube
  };
  NearestObstacle nearest_obstacle(const Vec3& centre, double within) const;
  double disturbance_weight() const;
  const Vec3& active_anchor() const;
  double static_length() const;
  Telemetry sense();
  void pop_contact();
  void record(SimEvent::Kind kind, const Vec3& position, ObjectId object = kFreeSpace);

  const VoxelMap& map_;
  Vec3 reel_;
  double uav_radius_;
  double max_tether_length_;
  RateLimits limits_;
  SimConfig config_;
  double catenary_parameter_;  // a = H / (rho g) of the free segment, metres
  int steps_per_telemetry_;
  ScalarField distance_;  // the map's distance field, to skip the collision test when far
  HoverDisturbance disturbance_;
  std::mt19937_64 noise_rng_;  // sensor noise, apart from the disturbance's stream
  std::uint64_t steps_ = 0;
  double time_ = 0.0;
  FlightState state_ = FlightState::kPerched;
  Vec3 position_ = Vec3::Zero();  // true position: hold point + weighted disturbance
  Vec3 hold_ = Vec3::Zero();      // where the vehicle's controller holds it
  double yaw_ = 0.0;
  double gimbal_pitch_ = 0.0;
  VehicleCommand command_;  // the rates last sent
  VehicleCommand rates_;    // the rates acting now (first-order lag behind command_)
  std::vector<SimContact> contacts_;
  std::vector<ContactFrame> frames_;
  Vec3 last_clear_ = Vec3::Zero();  // the last UAV position the active anchor saw
  bool in_collision_ = false;
  bool at_max_length_ = false;
  double fall_speed_ = 0.0;
  double rest_height_ = 0.0;  // where a falling UAV comes to rest
  std::vector<SimEvent> events_;
  std::optional<Telemetry> latest_;  // sensed at the end of the last advance()
};

}  // namespace tava
