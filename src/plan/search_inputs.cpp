#include "search_inputs.hpp"

#include <limits>
#include <optional>
#include <stdexcept>

#include "tava/core/error.hpp"

namespace tava::plan_detail {

std::size_t checked_start_index(const VoxelMap& map, const InflatedMask& free, const Vec3& start,
                                const std::string& caller) {
  const GridGeometry& geometry = map.geometry();
  if (free.geometry.dims != geometry.dims || free.blocked.size() != geometry.voxel_count()) {
    throw std::invalid_argument(caller + ": the free mask is not on the map's grid");
  }
  const std::optional<Index3> start_voxel = geometry.voxel_containing(start);
  if (!start_voxel) throw InfeasibleError("the start lies outside the map");
  const std::size_t start_index = geometry.index(*start_voxel);
  if (free.blocked[start_index] != 0) {
    throw InfeasibleError("the start lies in an obstacle or within the UAV's radius of one");
  }
  return start_index;
}

std::vector<double> locale_costs(const InflatedMask& free, const StepCostModel& costs) {
  std::vector<double> locale(free.blocked.size(), std::numeric_limits<double>::infinity());
  for (std::size_t index = 0; index < free.blocked.size(); ++index) {
    if (free.blocked[index] == 0) locale[index] = costs.locale_cost(index);
  }
  return locale;
}

}  // namespace tava::plan_detail
