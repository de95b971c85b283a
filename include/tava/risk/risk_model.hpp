// A risk model: the risk elements in use, each with its probability mapping, built from a
// RiskConfig (config/risk-field.yaml and config/risk-paper.yaml document the two profiles).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tava/core/angles.hpp"
#include "tava/risk/probability_mapping.hpp"
#include "tava/risk/risk_element.hpp"

namespace tava {

struct ElementConfig {
  bool enabled = true;         // a disabled element is left out of the model
  ProbabilityMapping mapping;  // quantity (the element's unit, radians for angles) → probability
};

// One entry per built-in element. The member defaults are the field profile (RiskProfile::kField,
// config/risk-field.yaml, which gives the reason for every constant): hazards per metre of
// flight, chosen so that open flight reads small and the risk gathers where clearance,
// visibility, the tether and its contacts put it. The papers publish no constants, only the
// magnitudes of their worked examples; the paper profile (risk_profile(RiskProfile::kPaper),
// config/risk-paper.yaml) reproduces those.
struct RiskConfig {
  // Clearance, m: 0.02 per metre at the inflated obstacles' boundary, falling to 0 at 1 m.
  ElementConfig obstacle_distance{true,
                                  TrapezoidMapping{.c = 0.0, .d = 1.0, .peak = 0.02, .base = 0.0}};
  // Mean isovist length, m: 0.01 per metre in 1 m of free space or less, 0 from 3 m.
  ElementConfig visibility{true, TrapezoidMapping{.c = 1.0, .d = 3.0, .peak = 0.01, .base = 0.0}};
  // |a_i|, m: 0.001 per metre flown; proportional, so a diagonal is √2 (√3) times riskier.
  ElementConfig action_length{true, ProportionalMapping::through(0.001, 1.0)};
  // Turn angle, rad: 0.0005 per 45° (a 90° turn costs as much as 1 m of open flight).
  ElementConfig turn{true, ProportionalMapping::through(0.0005, deg_to_rad(45.0))};
  // Static + effective tether length, m: 0.002 per metre flown for every 10 m paid out.
  ElementConfig tether_length{true, ProportionalMapping::through(0.002, 10.0)};
  // Number of tether contacts: 0.01 per metre flown for each contact.
  ElementConfig contact_count{true, ProportionalMapping::through(0.01, 1.0)};
  // Elevation above the active anchor, rad: 0 below 70°, rising to 0.02 per metre from 85°.
  ElementConfig motion_singularity{
      true,
      TrapezoidMapping{.a = deg_to_rad(70.0), .b = deg_to_rad(85.0), .peak = 0.02, .base = 0.0}};
  // The step, m, that the per-state constants above describe: on a grid of resolution h each
  // state has exposure h / calibration_step (RiskState). 1 m: the constants are per metre.
  double calibration_step = 1.0;
  // The risk cap: the planner expands no state whose path risk would exceed it (a probability
  // in (0, 1]; 1: no cap). A flight more likely to fail than not is no plan.
  double max_risk = 0.5;

  ElementConfig& element(RiskElementKind kind);
  const ElementConfig& element(RiskElementKind kind) const;
};

// The named sets of constants a risk configuration starts from (docs/architecture.md, "Risk
// profiles").
enum class RiskProfile {
  kField,  // the default, RiskConfig{}: readable hazards per metre (config/risk-field.yaml)
  kPaper,  // the paper's per-state magnitudes, Table 3.1 and the staircase tables
           // (config/risk-paper.yaml)
};
inline constexpr std::size_t kRiskProfileCount = 2;

std::string_view risk_profile_name(RiskProfile profile);  // "field", "paper"
std::optional<RiskProfile> risk_profile_from_name(std::string_view name);
// The profile's configuration: every element, the calibration step and the cap.
RiskConfig risk_profile(RiskProfile profile);

class RiskModel {
 public:
  // The enabled elements of `config`, in RiskElementKind order.
  explicit RiskModel(const RiskConfig& config = {});
  // Any elements (none may be null), in the order given; calibrated on `calibration_step`.
  explicit RiskModel(std::vector<std::unique_ptr<RiskElement>> elements,
                     double calibration_step = RiskConfig{}.calibration_step,
                     double max_risk = RiskConfig{}.max_risk);

  std::size_t element_count() const { return elements_.size(); }
  const RiskElement& element(std::size_t index) const { return *elements_.at(index); }
  std::vector<std::string> element_names() const;
  double calibration_step() const { return calibration_step_; }
  double max_risk() const { return max_risk_; }  // RiskConfig::max_risk
  // The exposure of a state of a grid with this resolution (RiskState::exposure).
  double exposure_for_step(double step) const { return step / calibration_step_; }
  // Indices of the elements of one category, in model order.
  const std::vector<std::size_t>& elements_in(RiskCategory category) const;
  // The most trailing states any element of `category` reads (0 when it has none).
  std::size_t history(RiskCategory category) const;

  // Σ log(1 − r_k) over the elements of `category` at the last state of `prefix`: ≤ 0, −inf when
  // some r_k is 1. A planner's edge cost is minus the sum over the categories; it may cache the
  // locale and action sums and recompute only the traverse one.
  double log_survival(std::span<const RiskState> prefix, RiskCategory category) const;

 private:
  void index_categories();

  std::vector<std::unique_ptr<RiskElement>> elements_;
  std::array<std::vector<std::size_t>, 3> by_category_;
  double calibration_step_ = RiskConfig{}.calibration_step;
  double max_risk_ = RiskConfig{}.max_risk;
};

}  // namespace tava
