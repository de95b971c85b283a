#include "tava/session/flight_setup.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "tava/core/error.hpp"
#include "tava/session/plan_report.hpp"
#include "tava/sim/hover_disturbance.hpp"

namespace tava {

const std::map<std::string, LocalizationModel>& localization_names() {
  static const std::map<std::string, LocalizationModel> names = {
      {"straight", LocalizationModel::kStraight},
      {"catenary", LocalizationModel::kCatenary},
      {"two-ended", LocalizationModel::kTwoEndedCatenary}};
  return names;
}

const char* localization_name(LocalizationModel model) {
  for (const auto& [name, value] : localization_names()) {
    if (value == model) {
      return name.c_str();
    }
  }
  return "unknown";
}

SimConfig sim_config_for(const Scenario& scenario, std::uint64_t seed,
                         const FlightSettings& settings, bool contact_slip, const SimConfig& base) {
  SimConfig config = base;
  config.seed = seed;
  config.hover_wander = settings.hover_wander;
  config.horizontal_tension = settings.sim_tension;
  config.contact_slip = contact_slip;
  config.take_off_height = scenario.uav.hover_height;
  const double excursion = wander_excursion_95(config.hover_wander);
  const double room = scenario.uav.radius - scenario.uav.body_radius;
  if (room < excursion) {
    spdlog::warn(
        "the flight tolerance (uav.radius {:.2f} m) leaves {:.2f} m beside the {:.2f} m airframe "
        "(uav.body_radius) for the hover, which strays {:.2f} m 19 times in 20 (--hover-wander "
        "{:g}): where the plan passes an obstacle at the tolerance, expect the airframe to touch "
        "it",
        scenario.uav.radius, room, scenario.uav.body_radius, excursion, config.hover_wander);
  }
  return config;
}

void configure_executor(const FlightSettings& settings, const VoxelMap& map,
                        ExecutorConfig& config) {
  config.follower.primitive = settings.primitive;
  config.follower.localization = settings.localization;
  config.tension.prior_tension = settings.prior_tension;
  config.estimate_plausible = plausible_estimate_rule(map, settings.plausibility_margin);
  config.follower.wander_contact = nullptr;
  if (settings.wander_radius > 0.0) {
    WanderContactConfig wander;
    wander.radius = settings.wander_radius;
    config.follower.wander_contact = wander_contact_lookup(map, wander);
  }
}

std::function<bool(const Vec3&)> plausible_estimate_rule(const VoxelMap& map, double margin) {
  return [&map, margin](const Vec3& estimate) {
    const GridGeometry& geometry = map.geometry();
    const Vec3 low = geometry.origin - Vec3::Constant(margin);
    const Vec3 high = geometry.max_corner() + Vec3::Constant(margin);
    if ((estimate.array() < low.array()).any() || (estimate.array() > high.array()).any()) {
      return false;
    }
    return !map.occupied_at(estimate);
  };
}

void ClearanceRecord::add(const TetheredUavSim& sim, double dt) {
  const double distance = sim.obstacle_distance(2.0 * uav_.radius);
  min_ = std::min(min_, distance);
  if (distance < uav_.radius) {
    below_tolerance_ += dt;
  }
}

nlohmann::json ClearanceRecord::json() const {
  return {{"min_m", std::isfinite(min_) ? nlohmann::json(min_) : nlohmann::json(nullptr)},
          {"below_tolerance_s", below_tolerance_},
          {"tolerance_m", uav_.radius},
          {"body_m", uav_.body_radius}};
}

FlightTrace::FlightTrace(const std::string& path) {
  if (path.empty()) {
    return;
  }
  file_.open(path, std::ios::trunc);
  if (!file_) {
    throw UsageError(path + ": cannot write");
  }
  file_ << "time_s,true_x,true_y,true_z,estimate_x,estimate_y,estimate_z,waypoint,"
           "planned_contacts,wrapped_contacts,sim_contacts\n";
}

void FlightTrace::add(const Telemetry& telemetry, const FollowerStatus& status,
                      const TetheredUavSim& sim) {
  if (!file_.is_open()) {
    return;
  }
  const Vec3& truth = sim.true_position();
  file_ << fmt::format("{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{},{},{},{}\n",
                       telemetry.time, truth.x(), truth.y(), truth.z(), status.estimate.x(),
                       status.estimate.y(), status.estimate.z(), status.waypoint,
                       status.contact_count, status.wrapped_count, sim.tether_contacts().size());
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

}  // namespace tava
