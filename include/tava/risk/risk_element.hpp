// Risk elements: what can make the tethered UAV fail at a state of its path, and how likely
// that is given the path so far ([Xiao2020risk: the risk definition and universe]).
//
// A path is a sequence of states s_0..s_n. Element k gives r_k(s_0..s_i), the probability that
// it causes a failure at state i given that s_0..s_{i−1} were finished. Elements come in three
// categories by how much history they read:
//   locale   — s_i only (distance to obstacles, visibility);
//   action   — s_{i−2}, s_{i−1}, s_i (action length, turn);
//   traverse — the whole prefix (tether length, contact count, motion singularity).
// A planner caches locale and action terms per state and per incoming direction; traverse terms
// depend on the path taken, so it must carry what they need in its search label.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "tava/core/types.hpp"
#include "tava/risk/probability_mapping.hpp"

namespace tava {

enum class RiskCategory { kLocale, kAction, kTraverse };

std::string_view category_name(RiskCategory category);  // "locale", "action", "traverse"

// What a state carries for risk evaluation. The caller computes each quantity from the map and
// the tether model: the tether quantities come from the contact planner run on the prefix
// s_0..s_i (a planner carries them in its label), so an element never re-runs it. The defaults
// are the benign values (open space, no tether), so a field the caller forgets carries no risk.
struct RiskState {
  Vec3 position = Vec3::Zero();  // the UAV's centre, world frame, metres
  // Distance to the closest obstacle relative to the flight tolerance ([Xiao2020risk: the risk
  // universe]): distance from the UAV's centre to the nearest obstacle minus the UAV's radius,
  // metres. 0 on the boundary of the inflated obstacles, negative inside it; +inf when no obstacle
  // is in range.
  double clearance = std::numeric_limits<double>::infinity();
  // Mean isovist length: the mean free ray length around the state ([Xiao2020risk: the risk
  // universe]), metres.
  double visibility = std::numeric_limits<double>::infinity();
  double tether_length = 0.0;  // static + effective tether length at this state, metres
  int contact_count = 0;       // tether contacts at this state (the reel is not one)
  // Elevation of the UAV above the active anchor (the last contact point, or the reel),
  // radians in [−pi/2, pi/2]; near pi/2 the azimuth is undefined (the motion singularity).
  double anchor_elevation = 0.0;
  // How many calibrated states this state stands for. The element constants are per state of
  // the grid they were calibrated on (RiskConfig::calibration_step); a state of a finer grid is
  // a shorter stretch of flight, so its locale and traverse risks compound as
  // 1 − (1 − r)^exposure, a hazard per metre. Action elements already scale with the step (or
  // count events: a turn), so exposure leaves them alone. 1: the calibrated grid.
  double exposure = 1.0;
};

// Reads every state of the prefix; see RiskElement::history().
inline constexpr std::size_t kWholePrefix = std::numeric_limits<std::size_t>::max();

// One risk element: a quantity of the path's prefix, mapped to a probability.
class RiskElement {
 public:
  RiskElement(std::string name, RiskCategory category, ProbabilityMapping mapping);
  virtual ~RiskElement() = default;
  RiskElement(const RiskElement&) = delete;
  RiskElement& operator=(const RiskElement&) = delete;

  const std::string& name() const { return name_; }
  RiskCategory category() const { return category_; }
  const ProbabilityMapping& mapping() const { return mapping_; }

  // How many trailing states of the prefix quantity() reads: 1 for locale elements, 3 for action
  // elements; a traverse element may read all (kWholePrefix). The built-in traverse elements
  // return 1 because they read the tether quantities the caller stored in the last state — their
  // value still depends on the whole path, which is why they are not locale elements.
  virtual std::size_t history() const = 0;

  // The element's quantity at the last state of `prefix` = s_0..s_i (at least one state; a
  // caller may pass only the last history() states). Units are the element's own.
  virtual double quantity(std::span<const RiskState> prefix) const = 0;

  // r_k(s_0..s_i) = mapping(quantity(prefix)), in [0, 1], compounded over the last state's
  // exposure for locale and traverse elements. Throws std::invalid_argument for an empty
  // prefix, a NaN quantity or an exposure that is not finite and positive, naming the element.
  double probability(std::span<const RiskState> prefix) const;

 private:
  std::string name_;
  RiskCategory category_;
  ProbabilityMapping mapping_;
};

// The seven built-in elements of the tethered UAV: the paper's six ([Xiao2020tava: the staircase
// demonstration]) and the motion singularity ([Xiao2020risk: the risk universe]).
enum class RiskElementKind {
  kObstacleDistance,  // locale: clearance, metres
  kVisibility,        // locale: mean isovist length, metres
  kActionLength,      // action: |s_i − s_{i−1}|, metres (0 at s_0)
  kTurn,              // action: angle between a_i and a_{i−1}, radians in [0, pi] (0 before s_2)
  kTetherLength,      // traverse: static + effective tether length, metres
  kContactCount,      // traverse: number of tether contacts
  // traverse: elevation above the active anchor, radians. [Xiao2020risk: the risk universe] lists
  // the singularity as a locale element because it measured elevation above the reel; above the
  // active contact, which depends on the path, it is a traverse element (with no contacts it is a
  // function of s_i).
  kMotionSingularity,
};
inline constexpr std::size_t kRiskElementKindCount = 7;

// The name used in configuration files and reports: "obstacle_distance", "visibility",
// "action_length", "turn", "tether_length", "contact_count", "motion_singularity".
std::string_view element_name(RiskElementKind kind);
std::optional<RiskElementKind> element_kind_from_name(std::string_view name);
RiskCategory element_category(RiskElementKind kind);
// True for elements whose quantity is an angle (configuration files write it in degrees).
bool element_quantity_is_angle(RiskElementKind kind);

std::unique_ptr<RiskElement> make_risk_element(RiskElementKind kind, ProbabilityMapping mapping);

}  // namespace tava
