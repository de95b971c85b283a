// The tethered UAV as tava sees it: telemetry in, rate commands out, take-off and landing.
// Close to the Fotokite Pro's command set ([Fotokite: the SDK interface]) so a hardware adapter can
// map it one to one; the adapter converts the SDK's conventions (elevation from gravity, encoder
// ticks, azimuth from the initialization heading) into these.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <stdexcept>

#include "tava/core/rate_limits.hpp"

namespace tava {

enum class FlightState {
  kPerched,        // on the landing platform, motors off
  kTakingOff,      // climbing to the hover point above the reel
  kFlying,         // accepts rate commands
  kLanding,        // reeling in to the platform
  kMotorsStopped,  // after a motor stop (emergency); nothing more happens
};
const char* to_string(FlightState state);

struct Telemetry {
  // On the control loop's clock, seconds: when the simulator sampled it, or when the hardware
  // adapter received it. The loop's `now` minus this is the sample's age.
  double time = 0.0;
  double arc_length = 0.0;  // tether paid out from the reel (encoder), metres
  double elevation = 0.0;   // tether elevation at the UAV, up from horizontal, rad
  double azimuth = 0.0;     // tether azimuth at the UAV, world frame, rad
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // body to world
  double gimbal_pitch = 0.0;                                     // rad, positive up
  FlightState state = FlightState::kPerched;
};

// Yaw of an attitude quaternion about +z (camera yaw equals vehicle yaw).
double yaw_of(const Eigen::Quaterniond& attitude);

struct VehicleCommand {
  double length_rate = 0.0;     // m/s, positive pays tether out
  double elevation_rate = 0.0;  // rad/s
  double azimuth_rate = 0.0;    // rad/s
  double yaw_rate = 0.0;        // rad/s
  double gimbal_rate = 0.0;     // rad/s of gimbal pitch
};

// Every rate zero: the vehicle holds its tether angles and length (and its view).
inline bool holds_still(const VehicleCommand& command) {
  return command.length_rate == 0.0 && command.elevation_rate == 0.0 &&
         command.azimuth_rate == 0.0 && command.yaw_rate == 0.0 && command.gimbal_rate == 0.0;
}

// A command that is not finite or exceeds the vehicle's limits; the message names the field.
class CommandError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws CommandError unless every rate is finite and within `limits` (a relative slack of
// 1e-9 absorbs rounding in clamped commands).
void check_command(const VehicleCommand& command, const RateLimits& limits);

class TetheredVehicle {
 public:
  virtual ~TetheredVehicle() = default;

  // The newest telemetry sample, or nothing before the first; never waits. A lost link shows as
  // no new samples: the newest one grows old.
  virtual std::optional<Telemetry> latest_telemetry() const = 0;
  // Sends rate commands; they hold until the next command. Never waits. Throws CommandError.
  virtual void send(const VehicleCommand& command) = 0;
  virtual void take_off() = 0;    // from kPerched: climb to the hover point above the reel
  virtual void land() = 0;        // from kFlying: reel in to the platform
  virtual void motor_stop() = 0;  // immediately, in any state
  virtual const RateLimits& limits() const = 0;
  // Seconds between telemetry samples.
  virtual double telemetry_period() const = 0;
};

// A vehicle whose time the caller steps: the simulator, and the doubles tests fly. The clock
// of a simulated-time loop is its time().
class SteppedVehicle : public TetheredVehicle {
 public:
  // Moves the vehicle on by one telemetry period; a new sample then arrives (unless the link is
  // lost).
  virtual void advance() = 0;
  // Seconds since it started.
  virtual double time() const = 0;
};

}  // namespace tava
