// Flying the simulator from its ground truth, for tests and benchmarks: a proportional
// position controller that commands tether rates about the sim's own active anchor.
#pragma once

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <vector>

#include "tava/core/tether_coordinates.hpp"
#include "tava/sim/tethered_uav_sim.hpp"

namespace tava::test_support {

// Advances the vehicle one telemetry period and returns the sample that arrived.
inline Telemetry next_sample(SteppedVehicle& vehicle) {
  vehicle.advance();
  return *vehicle.latest_telemetry();
}

struct ChaseConfig {
  double gain = 1.0;           // 1/s: Cartesian velocity per metre of position error
  double top_speed = 0.5;      // m/s
  double limit_margin = 1e-3;  // commands stay this fraction inside the rate limits
};

// The rates that move the true UAV toward `target` in a straight line (the Jacobian's
// least-squares inverse about the active anchor, so the zenith is no trouble), scaled as a
// whole into the limits so the direction survives the clamp.
inline VehicleCommand chase(const TetheredUavSim& sim, const Vec3& target,
                            const ChaseConfig& config = {}) {
  const std::vector<Vec3> polyline = sim.tether_polyline();
  const Vec3& uav = polyline.back();
  const Vec3& anchor = polyline[polyline.size() - 2];
  Vec3 velocity = config.gain * (target - uav);
  if (velocity.norm() > config.top_speed) {
    velocity *= config.top_speed / velocity.norm();
  }
  const Mat3 jacobian = tether_jacobian(to_tether(uav - anchor));
  const Vec3 rates = jacobian.jacobiSvd(Eigen::ComputeFullU | Eigen::ComputeFullV).solve(velocity);
  const RateLimits& limits = sim.limits();
  const double usable = 1.0 - config.limit_margin;
  double scale = 1.0;
  const double caps[3] = {limits.length, limits.elevation, limits.azimuth};
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(rates[axis]) > usable * caps[axis]) {
      scale = std::min(scale, usable * caps[axis] / std::abs(rates[axis]));
    }
  }
  VehicleCommand command;
  command.length_rate = scale * rates[0];
  command.elevation_rate = scale * rates[1];
  command.azimuth_rate = scale * rates[2];
  return command;
}

// Flies toward `target` until the true position is within `tolerance` or `timeout` simulated
// seconds pass; returns whether it arrived. Ends with zero rates sent.
inline bool fly_to(TetheredUavSim& sim, const Vec3& target, double tolerance, double timeout,
                   const ChaseConfig& config = {}) {
  const double end = sim.time() + timeout;
  bool arrived = false;
  while (sim.time() < end) {
    if ((sim.true_position() - target).norm() <= tolerance) {
      arrived = true;
      break;
    }
    sim.send(chase(sim, target, config));
    sim.advance();
  }
  sim.send(VehicleCommand{});
  return arrived;
}

// Takes off and waits for kFlying (at most `timeout` simulated seconds).
inline bool take_off(TetheredUavSim& sim, double timeout = 60.0) {
  sim.take_off();
  const double end = sim.time() + timeout;
  while (sim.state() != FlightState::kFlying && sim.time() < end) {
    sim.advance();
  }
  return sim.state() == FlightState::kFlying;
}

}  // namespace tava::test_support
