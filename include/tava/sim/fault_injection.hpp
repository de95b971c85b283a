// Fault injection for missions in the simulator: a TetheredVehicle that passes everything to
// another one, but loses its telemetry over given windows of time.
#pragma once

#include <vector>

#include "tava/vehicle/tethered_vehicle.hpp"

namespace tava {

// Telemetry lost from `start` for `duration` seconds of vehicle time: the samples still come
// (time and flight state stay valid) but the tether and attitude readings are NaN, as a
// hardware adapter reports a dropped link.
struct TelemetryOutage {
  double start = 0.0;     // seconds
  double duration = 0.0;  // seconds
};

class FaultInjectingVehicle final : public TetheredVehicle {
 public:
  // `vehicle` must outlive this one. Throws std::invalid_argument on a negative or non-finite
  // window.
  FaultInjectingVehicle(TetheredVehicle& vehicle, std::vector<TelemetryOutage> outages);

  Telemetry wait_for_telemetry() override;
  void send(const VehicleCommand& command) override { vehicle_.send(command); }
  void take_off() override { vehicle_.take_off(); }
  void land() override { vehicle_.land(); }
  void motor_stop() override { vehicle_.motor_stop(); }
  const RateLimits& limits() const override { return vehicle_.limits(); }
  double telemetry_period() const override { return vehicle_.telemetry_period(); }

  std::size_t samples_lost() const { return samples_lost_; }

 private:
  TetheredVehicle& vehicle_;
  std::vector<TelemetryOutage> outages_;
  std::size_t samples_lost_ = 0;
};

}  // namespace tava
