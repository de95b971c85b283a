#include "tava/sim/fault_injection.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace tava {

FaultInjectingVehicle::FaultInjectingVehicle(SteppedVehicle& vehicle,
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

void FaultInjectingVehicle::advance() {
  vehicle_.advance();
  const std::optional<Telemetry> sample = vehicle_.latest_telemetry();
  if (!sample) return;
  for (const TelemetryOutage& outage : outages_) {
    if (sample->time >= outage.start && sample->time < outage.start + outage.duration) {
      ++samples_lost_;
      return;
    }
  }
  arrived_ = sample;
}

}  // namespace tava
