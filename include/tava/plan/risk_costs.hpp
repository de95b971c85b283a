// The risk model seen through the planner's narrow interface: each category's elements turned
// into -log(1 - r) step costs on the map's grid.
#pragma once

#include "tava/map/scalar_field.hpp"
#include "tava/plan/risk_search.hpp"
#include "tava/risk/risk_model.hpp"

namespace tava {

// The quantities a state carries, from the map's fields: clearance is the distance from the
// voxel centre to the nearest obstacle voxel's surface (the distance field's centre-to-centre
// distance less half a voxel) less the UAV's radius; visibility is the mean isovist length.
RiskState locale_risk_state(const ScalarField& distance, const ScalarField& visibility,
                            double uav_radius, const Index3& voxel);

// Locale and traverse terms carry the grid's exposure (RiskModel::exposure_for_step of the
// fields' resolution), as risk_states_of gives the evaluator, so the two agree.
class RiskStepCosts final : public StepCostModel {
 public:
  // The fields must be on one grid and outlive this object; so must the model.
  RiskStepCosts(const RiskModel& model, const ScalarField& distance, const ScalarField& visibility,
                double uav_radius);

  double locale_cost(std::size_t voxel) const override;
  double action_cost(int previous_move, int move) const override;
  double traverse_cost(const TetherState& tether) const override;

 private:
  const RiskModel& model_;
  const ScalarField& distance_;
  const ScalarField& visibility_;
  double uav_radius_;
  double exposure_;  // of every state of this grid (RiskState::exposure)
};

}  // namespace tava
