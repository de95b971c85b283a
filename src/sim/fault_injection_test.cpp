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
  EXPECT_FALSE(vehicle.latest_telemetry().has_value());  // nothing before the first step
  std::size_t lost = 0;
  while (sim.time() < 4.0) {
    vehicle.advance();
    const double now = vehicle.time();
    const bool inside = (now >= 1.0 && now < 1.5) || (now >= 3.0 && now < 3.25);
    ASSERT_TRUE(vehicle.latest_telemetry().has_value());
    const Telemetry telemetry = *vehicle.latest_telemetry();
    if (inside) {
      // Nothing new arrives: the newest sample is from before the window, and grows old.
      EXPECT_LT(telemetry.time, now - 1e-9) << now;
      EXPECT_TRUE(telemetry.time < 1.0 || (telemetry.time >= 1.5 && telemetry.time < 3.0)) << now;
    } else {
      EXPECT_EQ(telemetry.time, now);
      EXPECT_EQ(telemetry.arc_length, sim.latest_telemetry()->arc_length);
    }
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
