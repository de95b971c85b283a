#include "flight_setup.hpp"

#include <optional>

namespace tava::cli {

SimConfig sim_config_for(const Scenario& scenario, std::uint64_t seed, double hover_wander,
                         bool contact_slip) {
  SimConfig config;
  config.seed = seed;
  config.hover_wander = hover_wander;
  config.contact_slip = contact_slip;
  config.take_off_height = scenario.uav.hover_height;
  return config;
}

std::function<bool(const Vec3&)> plausible_estimate_rule(const VoxelMap& map, double margin) {
  return [&map, margin](const Vec3& estimate) {
    const GridGeometry& geometry = map.geometry();
    const Vec3 low = geometry.origin - Vec3::Constant(margin);
    const Vec3 high = geometry.max_corner() + Vec3::Constant(margin);
    if ((estimate.array() < low.array()).any() || (estimate.array() > high.array()).any()) {
      return false;
    }
    const std::optional<Index3> voxel = geometry.voxel_containing(estimate);
    return !voxel || !map.occupied(*voxel);
  };
}

nlohmann::json events_json(const TetheredUavSim& sim) {
  nlohmann::json events = nlohmann::json::array();
  for (const SimEvent& event : sim.events()) {
    events.push_back({{"time_s", event.time},
                      {"kind", to_string(event.kind)},
                      {"position", json_of(event.position)},
                      {"object", event.object}});
  }
  return events;
}

std::size_t count_events(const TetheredUavSim& sim, SimEvent::Kind kind) {
  std::size_t count = 0;
  for (const SimEvent& event : sim.events()) count += event.kind == kind ? 1U : 0U;
  return count;
}

}  // namespace tava::cli
