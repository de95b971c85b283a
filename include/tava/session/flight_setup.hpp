// What every front end that flies the simulator shares: the flight settings, the simulator as
// the scenario describes it, the executor's localization, tension prior and rule for an
// estimate that cannot be right, and the records kept against ground truth.
#pragma once

#include <cstdint>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tava/assist/executor.hpp"
#include "tava/scenario/scenario.hpp"
#include "tava/sim/tethered_uav_sim.hpp"
#include "tava/tether/wander_contact.hpp"

namespace tava {

// How a simulated flight is flown and sensed (docs/formats.md, "tava fly": each has an option).
struct FlightSettings {
  PrimitiveKind primitive = PrimitiveKind::kPosition;  // --primitive position|velocity
  std::string trace;  // --trace: the per-tick trace (CSV); none when empty
  LocalizationModel localization = LocalizationModel::kTwoEndedCatenary;  // --localization
  double hover_wander = SimConfig{}.hover_wander;                         // --hover-wander, metres
  double plausibility_margin = 1.0;  // m beyond the map an estimate may lie before it is a fault
  double sim_tension = SimConfig{}.horizontal_tension;  // --sim-tension: the simulated tether's
                                                        // true horizontal tension, N
  double prior_tension = TensionEstimateConfig{}.prior_tension;  // --prior-tension, N: the
                                                                 // estimate's starting value
  double wander_radius = WanderContactConfig{}.radius;  // --wander-radius, m: edges the free
                                                        // segment passes this close to are
                                                        // candidates (0: planned ones only)
};
// The localization models by name: "straight", "catenary" (the paper's half-catenary) and
// "two-ended".
const std::map<std::string, LocalizationModel>& localization_names();
const char* localization_name(LocalizationModel model);

// The simulator's settings for a scenario: `base` (a tuning file's, or the defaults) with the
// seed, hover disturbance, tether tension, contact slip, and the scenario's hover height as the
// take-off height.
SimConfig sim_config_for(const Scenario& scenario, std::uint64_t seed,
                         const FlightSettings& settings, bool contact_slip,
                         const SimConfig& base = {});

// The executor's primitive, localization model, tension prior, wander contacts and
// plausibility rule from the settings.
// `map` must outlive the executor.
void configure_executor(const FlightSettings& settings, const VoxelMap& map,
                        ExecutorConfig& config);

// Localization has failed when it puts the UAV inside an obstacle or more than `margin` metres
// outside the map (beyond what sag, noise and wander explain near the map's sides). `map`
// must outlive the rule.
std::function<bool(const Vec3&)> plausible_estimate_rule(const VoxelMap& map, double margin);

// How close the true UAV came to obstacles: the simulator's collisions are of the airframe
// (`body_radius`), the planner keeps the flight tolerance (`radius`) clear; this measures the
// margin between them.
class ClearanceRecord {
 public:
  explicit ClearanceRecord(const UavSpec& uav) : uav_(uav) {}
  // One control tick `dt` seconds long, at the simulator's true position.
  void add(const TetheredUavSim& sim, double dt);
  // min_m (the closest the centre came to an obstacle, metres; capped at twice the tolerance),
  // below_tolerance_s (time closer than the tolerance), tolerance_m, body_m.
  nlohmann::json json() const;
  double below_tolerance_s() const { return below_tolerance_; }

 private:
  UavSpec uav_;
  double min_ = std::numeric_limits<double>::infinity();
  double below_tolerance_ = 0.0;
};

// The per-tick trace CSV (docs/formats.md, "tava fly"); closed when `path` is empty.
class FlightTrace {
 public:
  // Throws UsageError (exit 2) naming the file when it cannot be written.
  explicit FlightTrace(const std::string& path);
  void add(const Telemetry& telemetry, const FollowerStatus& status, const TetheredUavSim& sim);

 private:
  std::ofstream file_;
};

// Every simulator event as JSON: time_s, kind, position, object (docs/formats.md, "tava fly").
nlohmann::json events_json(const TetheredUavSim& sim);

// How many of the simulator's events are of this kind.
std::size_t count_events(const TetheredUavSim& sim, SimEvent::Kind kind);

}  // namespace tava
