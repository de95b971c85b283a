// What `tava fly` and `tava assist` share to fly in the simulator: the simulator as the
// scenario describes it, and the executor's rule for an estimate that cannot be right.
#pragma once

#include <cstdint>
#include <functional>

#include "cli_common.hpp"
#include "tava/sim/tethered_uav_sim.hpp"

namespace tava::cli {

// The simulator's settings for a scenario: seed, hover disturbance, contact slip, and the
// scenario's hover height as the take-off height.
SimConfig sim_config_for(const Scenario& scenario, std::uint64_t seed, double hover_wander,
                         bool contact_slip);

// Localization has failed when it puts the UAV inside an obstacle or more than `margin` metres
// outside the map (beyond what sag, noise and wander explain near the map's sides). `map`
// must outlive the rule.
std::function<bool(const Vec3&)> plausible_estimate_rule(const VoxelMap& map, double margin);

// Every simulator event as JSON: time_s, kind, position, object (docs/formats.md, "tava fly").
nlohmann::json events_json(const TetheredUavSim& sim);

// How many of the simulator's events are of this kind.
std::size_t count_events(const TetheredUavSim& sim, SimEvent::Kind kind);

}  // namespace tava::cli
