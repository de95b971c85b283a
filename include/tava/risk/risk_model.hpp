// A risk model: the risk elements in use, each with its probability mapping, built from a
// RiskConfig (config/risk-default.yaml documents the same defaults with their sources).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tava/core/angles.hpp"
#include "tava/risk/probability_mapping.hpp"
#include "tava/risk/risk_element.hpp"

namespace tava {

struct ElementConfig {
  bool enabled = true;         // a disabled element is left out of the model
  ProbabilityMapping mapping;  // quantity (the element's unit, radians for angles) → probability
};

// One entry per built-in element. The papers publish no constants (cited-methods §3.3), only the
// magnitudes of their examples; each default reproduces those magnitudes, as noted. [I] marks a
// choice of ours where nothing is published.
struct RiskConfig {
  // Clearance, m. §3.3 and the staircase tables (§3.5) show 0.01–0.04 per state: 0.04 at the
  // inflated obstacles' boundary, falling linearly to 0.01 at 1.2 m (three 0.4 m voxels) [I].
  ElementConfig obstacle_distance{true,
                                  TrapezoidMapping{.c = 0.0, .d = 1.2, .peak = 0.04, .base = 0.01}};
  // Mean isovist length, m. The staircase tables show 0–0.04: 0.04 at 1 m or less, falling to 0
  // at 3 m (the open centre of a 6 m wide stairwell) [I].
  ElementConfig visibility{true, TrapezoidMapping{.c = 1.0, .d = 3.0, .peak = 0.04, .base = 0.0}};
  // |a_i|, m. The staircase tables give 0.04 for an orthogonal 0.4 m step (and 0.05–0.06 for
  // longer ones); proportional, so a diagonal is √2 (a space diagonal √3) times riskier, as §3.2
  // asks ("at least √2").
  ElementConfig action_length{true, ProportionalMapping::through(0.04, 0.4)};
  // Turn angle, rad. §3.3: 0.02 for a 45° and 0.04 for a 90° heading change. The staircase
  // tables print 0.05 for their turns, whose angles are not published (0.05 is a 112.5° turn
  // here); we keep the only published angle-to-risk pair.
  ElementConfig turn{true, ProportionalMapping::through(0.02, deg_to_rad(45.0))};
  // Static + effective tether length, m. The staircase tables rise from 0.01 at take-off to 0.04
  // at the viewpoints, about 5 m of tether from the reel: 0.04 per 5 m, proportional (§3.3).
  ElementConfig tether_length{true, ProportionalMapping::through(0.04, 5.0)};
  // Number of tether contacts. Table 3.1: 0.03 per state with one contact; proportional (§3.3).
  ElementConfig contact_count{true, ProportionalMapping::through(0.03, 1.0)};
  // Elevation above the active anchor, rad. Not published: the staircase flights used position
  // control to avoid the singularity (§3.5). 0 below 70°, rising to 0.1 at 85° and above [I].
  ElementConfig motion_singularity{
      true,
      TrapezoidMapping{.a = deg_to_rad(70.0), .b = deg_to_rad(85.0), .peak = 0.1, .base = 0.0}};
  // The step, m, that the per-state constants above describe: the staircase's 0.4 m voxels
  // (§3.5). On a grid of resolution h each state has exposure h / calibration_step (RiskState).
  double calibration_step = 0.4;

  ElementConfig& element(RiskElementKind kind);
  const ElementConfig& element(RiskElementKind kind) const;
};

class RiskModel {
 public:
  // The enabled elements of `config`, in RiskElementKind order.
  explicit RiskModel(const RiskConfig& config = {});
  // Any elements (none may be null), in the order given; calibrated on `calibration_step`.
  explicit RiskModel(std::vector<std::unique_ptr<RiskElement>> elements,
                     double calibration_step = RiskConfig{}.calibration_step);

  std::size_t element_count() const { return elements_.size(); }
  const RiskElement& element(std::size_t index) const { return *elements_.at(index); }
  std::vector<std::string> element_names() const;
  double calibration_step() const { return calibration_step_; }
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
};

}  // namespace tava
