// Fault injection for missions in the simulator: a SteppedVehicle that passes everything to
// another one, but loses its link over given windows of time.
#pragma once

#include <optional>
#include <vector>

#include "tava/vehicle/tethered_vehicle.hpp"

namespace tava {

// The link lost from `start` for `duration` seconds of vehicle time: no samples arrive, so the
// newest one grows old, as on hardware. Commands still reach the vehicle.
struct TelemetryOutage {
  double start = 0.0;     // seconds
  double duration = 0.0;  // seconds
};

class FaultInjectingVehicle final : public SteppedVehicle {
 public:
  // `vehicle` must outlive this one. Throws std::invalid_argument on a negative or non-finite
  // window.
  FaultInjectingVehicle(SteppedVehicle& vehicle, std::vector<TelemetryOutage> outages);

  void advance() override;
  double time() const override { return vehicle_.time(); }
  std::optional<Telemetry> latest_telemetry() const override { return arrived_; }
  void send(const VehicleCommand& command) override { vehicle_.send(command); }
  void take_off() override { vehicle_.take_off(); }
  void land() override { vehicle_.land(); }
  void motor_stop() override { vehicle_.motor_stop(); }
  const RateLimits& limits() const override { return vehicle_.limits(); }
  double telemetry_period() const override { return vehicle_.telemetry_period(); }

  std::size_t samples_lost() const { return samples_lost_; }

 private:
  SteppedVehicle& vehicle_;
  std::vector<TelemetryOutage> outages_;
  std::optional<Telemetry> arrived_;  // the newest sample that got through
  std::size_t samples_lost_ = 0;
};

}  // namespace tava
