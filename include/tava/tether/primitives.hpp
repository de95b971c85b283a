// Tether-based motion primitives ([Xiao2019prim: motion primitives]): position control by three
// independent loops on (L, theta, phi), velocity control through the inverse Jacobian, and the
// composite the benchmarking paper proposed (position control inside a cone around the singularity
// above the active anchor).
#pragma once

#include "tava/core/rate_limits.hpp"
#include "tava/core/tether_coordinates.hpp"
#include "tava/core/types.hpp"

namespace tava {

// A rate command on the tether coordinates: reel speed and the angle rates at the UAV.
struct TetherRateCommand {
  double length_rate = 0.0;     // m/s, positive pays tether out
  double elevation_rate = 0.0;  // rad/s
  double azimuth_rate = 0.0;    // rad/s
};

struct PidGains {
  double proportional = 0.0;  // per second
  double integral = 0.0;      // per second squared
  double derivative = 0.0;    // dimensionless
};

struct PositionControlConfig {
  // Reel loop, (m/s) per m of length error. The elevation loop's time constant: a faster
  // reel pulls the UAV toward its anchor (a contact, on an obstacle) before it swings round.
  PidGains length{0.25, 0.0, 0.0};
  PidGains elevation{0.25, 0.0, 0.0};  // the Fotokite code's P gain, (rad/s) per rad
  PidGains azimuth{0.2, 0.0, 0.0};     // likewise
  double integral_limit = 0.5;         // anti-windup bound on each integrated error
  // Below this |cos(theta)| (measured or desired) the azimuth is undefined, straight above or
  // below the anchor: the azimuth loop commands nothing and forgets its integral there.
  double zenith_cos = 0.01;
};

// Three independent PID loops. Angle errors are unwrapped (an azimuth target across +-pi
// turns the short way); each output is clamped to its rate limit, and an integral stops
// growing while its output saturates in the error's direction (anti-windup). Throws
// std::invalid_argument on a negative or non-finite limit, and from update() on a
// non-finite input or dt <= 0.
class PositionPrimitive {
 public:
  PositionPrimitive(const PositionControlConfig& config, const RateLimits& limits);
  // `desired` and `measured` in the same tether coordinates (total length, angles at the
  // active anchor); dt > 0 seconds since the last call.
  TetherRateCommand update(const TetherCoordinates& desired, const TetherCoordinates& measured,
                           double dt);
  void reset();  // forgets integrals and last errors (on a new waypoint or anchor)

 private:
  PositionControlConfig config_;
  RateLimits limits_;
  double integral_[3] = {0.0, 0.0, 0.0};
  double last_error_[3] = {0.0, 0.0, 0.0};
  bool has_last_[3] = {false, false, false};  // per loop: the azimuth loop may pause
};

struct VelocityControlConfig {
  double speed = 0.1;                // alpha: commanded speed toward the waypoint, m/s
  double singularity_cone = 0.2618;  // rad (15 deg) around the vertical (up or down) at the anchor
  double slow_down_radius = 0.0;     // m; inside, speed scales with distance (0: off)
};

enum class PrimitiveKind {
  kPosition,  // three PID loops
  kVelocity,  // inverse Jacobian; position control inside the singularity cone (composite)
};

// u = J^-1 (alpha (p_d - p) / |p_d - p|) at the measured effective tether coordinates; the
// whole vector is scaled down together so every rate stays within its limit (the direction
// is kept). `in_cone` is set, and a zero command returned, when the effective elevation lies
// within the singularity cone or the Jacobian is singular: the caller switches primitive.
struct VelocityCommand {
  TetherRateCommand rates;
  bool in_cone = false;
};
VelocityCommand velocity_command(const TetherCoordinates& effective, const Vec3& position,
                                 const Vec3& target, const VelocityControlConfig& config,
                                 const RateLimits& limits);

// `rates` scaled down as a whole (direction kept) until each is within its limit; unchanged
// when they already are. A rate whose limit is 0 makes the whole command 0.
TetherRateCommand scale_into_limits(const TetherRateCommand& rates, const RateLimits& limits);

}  // namespace tava
