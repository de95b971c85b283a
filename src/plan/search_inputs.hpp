// What both min-risk searches (the fast one and its reference) check and precompute before
// searching: the start's voxel and every free voxel's locale cost.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tava/map/inflation.hpp"
#include "tava/map/voxel_map.hpp"
#include "tava/plan/risk_search.hpp"

namespace tava::plan_detail {

// The start's flat voxel index. std::invalid_argument (naming `caller`) when `free` is not on
// the map's grid; InfeasibleError when the start is outside the map or not free.
std::size_t checked_start_index(const VoxelMap& map, const InflatedMask& free, const Vec3& start,
                                const std::string& caller);

// Locale cost of every free voxel; +infinity where `free` blocks it. Locale terms do not
// depend on the path, so they are computed once.
std::vector<double> locale_costs(const InflatedMask& free, const StepCostModel& costs);

}  // namespace tava::plan_detail
