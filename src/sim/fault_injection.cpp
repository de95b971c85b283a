#include "tava/sim/fault_injection.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace tava {

FaultInjectingVehicle::FaultInjectingVehicle(TetheredVehicle& vehicle,
                                             std::vector<TelemetryOutage> outages)
    : vehicle_(vehicle), outages_(std::move(outages)) {
  for (const TelemetryOutage& outage : outages_) {
    if (!std::isfinite(outage.start) || !std::isfinite(outage.duration) || outage.start < 0.0 ||
        outage.duration < 0.0) {
      throw std::invalid_argument(
          "FaultInjectingVehicle: an outage needs a finite, non-negative start and duration");
    }
  }
}

Telemetry FaultInjectingVehicle::wait_for_telemetry() {
  Telemetry telemetry = vehicle_.wait_for_telemetry();
  for (const TelemetryOutage& outage : outages_) {
    if (telemetry.time >= outage.start && telemetry.time < outage.start + outage.duration) {
      constexpr double kLost = std::numeric_limits<double>::quiet_NaN();
      telemetry.arc_length = kLost;
      telemetry.elevation = kLost;
      telemetry.azimuth = kLost;
      telemetry.gimbal_pitch = kLost;
      telemetry.attitude = Eigen::Quaterniond(kLost, kLost, kLost, kLost);
      ++samples_lost_;
      break;
    }
  }
  return telemetry;
}

}  // namespace tava
