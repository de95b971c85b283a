#include "tava/plan/risk_costs.hpp"

#include <array>
#include <stdexcept>

namespace tava {

RiskState locale_risk_state(const ScalarField& distance, const ScalarField& visibility,
                            double uav_radius, const Index3& voxel) {
  RiskState state;
  state.position = distance.geometry.center(voxel);
  state.clearance =
      static_cast<double>(distance.at(voxel)) - 0.5 * distance.geometry.resolution - uav_radius;
  state.visibility = visibility.at(voxel);
  return state;
}

RiskStepCosts::RiskStepCosts(const RiskModel& model, const ScalarField& distance,
                             const ScalarField& visibility, double uav_radius)
    : model_(model),
      distance_(distance),
      visibility_(visibility),
      uav_radius_(uav_radius),
      exposure_(model.exposure_for_step(distance.geometry.resolution)) {
  if (distance.geometry.dims != visibility.geometry.dims ||
      distance.values.size() != visibility.values.size()) {
    throw std::invalid_argument("RiskStepCosts: the distance and visibility fields differ");
  }
}

double RiskStepCosts::locale_cost(std::size_t voxel) const {
  RiskState state = locale_risk_state(distance_, visibility_, uav_radius_,
                                      distance_.geometry.voxel_of_index(voxel));
  state.exposure = exposure_;
  return -model_.log_survival(std::span<const RiskState>(&state, 1), RiskCategory::kLocale);
}

double RiskStepCosts::action_cost(int previous_move, int move) const {
  // The last three states, relative to the new one; only their geometry matters.
  const double step = distance_.geometry.resolution;
  std::array<RiskState, 3> states;
  states[2].position = Vec3::Zero();
  states[1].position = -step * move_offsets()[static_cast<std::size_t>(move)].cast<double>();
  if (previous_move == kNoMove) {
    return -model_.log_survival(std::span<const RiskState>(states.data() + 1, 2),
                                RiskCategory::kAction);
  }
  states[0].position =
      states[1].position -
      step * move_offsets()[static_cast<std::size_t>(previous_move)].cast<double>();
  return -model_.log_survival(std::span<const RiskState>(states), RiskCategory::kAction);
}

double RiskStepCosts::traverse_cost(const TetherState& tether) const {
  RiskState state;
  state.tether_length = tether.length;
  state.contact_count = static_cast<int>(tether.contacts);
  state.anchor_elevation = tether.anchor_elevation;
  state.exposure = exposure_;
  return -model_.log_survival(std::span<const RiskState>(&state, 1), RiskCategory::kTraverse);
}

}  // namespace tava
