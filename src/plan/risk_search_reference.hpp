// The min-risk field computed the straightforward way: the first version of
// compute_risk_field (a binary heap with lazy deletion, the tether label stepped afresh at
// every relaxation, line of sight and relax answers in hash maps). Private to `plan`; it
// exists for the tests, which compare the optimized search with it.
#pragma once

#include <cstddef>
#include <vector>

#include "tava/plan/risk_search.hpp"

namespace tava::plan_detail::reference {

struct ReferenceField {
  std::vector<double> voxel_cost;  // per voxel: min over its components of -log(1 - risk)
  std::size_t expanded = 0;        // components expanded
  std::size_t anchors = 0;         // distinct contact stacks met
};

// The same contract as compute_risk_field.
ReferenceField reference_risk_field(const VoxelMap& map, const InflatedMask& free, const Vec3& reel,
                                    const Vec3& start, const StepCostModel& costs,
                                    const RiskSearchConfig& config = {});

}  // namespace tava::plan_detail::reference
