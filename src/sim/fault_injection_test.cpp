#include "tava/sim/fault_injection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tava/map/voxel_map.hpp"
#include "tava/sim/tethered_uav_sim.hpp"

namespace tava {
namespace {

TEST(FaultInjectingVehicle, LosesTelemetryOnlyInsideItsWindows) {
  const VoxelMap map(GridGeometry{Vec3(-3.0, -3.0, 0.0), 0.2, Index3(30, 30, 20)});
  TetheredUavSim sim(map, Vec3(0.0, 0.0, 0.1), 0.3, 10.0, RateLimits{}, SimConfig{});
  FaultInjectingVehicle vehicle(sim, {{1.0, 0.5}, {3.0, 0.25}});
  vehicle.take_off();
  std::size_t lost = 0;
  while (sim.time() < 4.0) {
    const Telemetry telemetry = vehicle.wait_for_telemetry();
    const bool inside = (telemetry.time >= 1.0 && telemetry.time < 1.5) ||
                        (telemetry.time >= 3.0 && telemetry.time < 3.25);
    EXPECT_EQ(std::isnan(telemetry.arc_length), inside) << telemetry.time;
    EXPECT_EQ(std::isnan(telemetry.elevation), inside) << telemetry.time;
    EXPECT_TRUE(std::isfinite(telemetry.time));
    lost += inside ? 1U : 0U;
  }
  EXPECT_EQ(vehicle.samples_lost(), lost);
  EXPECT_NEAR(static_cast<double>(lost) * sim.telemetry_period(), 0.75, 0.11);
  EXPECT_EQ(vehicle.limits().elevation, sim.limits().elevation);
}

TEST(FaultInjectingVehicle, RefusesBadWindows) {
  const VoxelMap map(GridGeometry{Vec3::Zero(), 0.5, Index3(4, 4, 4)});
  TetheredUavSim sim(map, Vec3(1.0, 1.0, 0.1), 0.3, 10.0, RateLimits{}, SimConfig{});
  EXPECT_THROW(FaultInjectingVehicle(sim, {{-1.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(FaultInjectingVehicle(sim, {{1.0, -1.0}}), std::invalid_argument);
  EXPECT_THROW(FaultInjectingVehicle(sim, {{std::nan(""), 1.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace tava
