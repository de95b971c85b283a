// The rate limits of a tethered UAV: what its controllers may command ([Fotokite: the SDK
// interface]).
#pragma once

namespace tava {

// Maximum magnitudes of the rate commands, shared by the motion primitives (which clamp to
// them) and the vehicles (which reject commands beyond them). Defaults are the Fotokite Pro's.
struct RateLimits {
  double length = 0.5;      // m/s of tether paid out or reeled in
  double elevation = 0.25;  // rad/s
  double azimuth = 0.2;     // rad/s
  double yaw = 0.4;         // rad/s
  double gimbal = 0.3;      // rad/s of gimbal pitch
};

}  // namespace tava
