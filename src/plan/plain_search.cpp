#include "tava/plan/plain_search.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "allowed_moves.hpp"
#include "tava/core/error.hpp"
#include "tava/plan/moves.hpp"

namespace tava {

PlainField plain_dijkstra(const InflatedMask& free, const Vec3& start,
                          const std::vector<double>& state_cost, double length_weight) {
  const GridGeometry& geometry = free.geometry;
  if (state_cost.size() != geometry.voxel_count()) {
    throw std::invalid_argument("plain_dijkstra: one state cost per voxel is needed");
  }
  const std::optional<Index3> start_voxel = geometry.voxel_containing(start);
  if (!start_voxel || free.blocked[geometry.index(*start_voxel)] != 0) {
    throw InfeasibleError(
        "the start lies outside the map or within the UAV's radius of an "
        "obstacle");
  }
  const std::vector<std::uint32_t> allowed = plan_detail::allowed_moves(free);
  const auto& offsets = move_offsets();
  std::array<double, kMoveCount> move_length{};
  for (int move = 0; move < kMoveCount; ++move) {
    move_length[static_cast<std::size_t>(move)] =
        length_weight * geometry.resolution *
        offsets[static_cast<std::size_t>(move)].cast<double>().norm();
  }

  PlainField field;
  field.geometry = geometry;
  field.start = *start_voxel;
  field.cost.assign(geometry.voxel_count(), std::numeric_limits<double>::infinity());
  field.parent.assign(geometry.voxel_count(), 0);
  std::vector<std::uint8_t> closed(geometry.voxel_count(), 0);
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto start_index = static_cast<std::uint32_t>(geometry.index(*start_voxel));
  field.cost[start_index] = 0.0;
  field.parent[start_index] = start_index;
  open.emplace(0.0, start_index);
  while (!open.empty()) {
    const auto [cost, voxel] = open.top();
    open.pop();
    if (closed[voxel] != 0) continue;
    closed[voxel] = 1;
    ++field.expanded;
    const Index3 here = geometry.voxel_of_index(voxel);
    for (int move = 0; move < kMoveCount; ++move) {
      if (((allowed[voxel] >> static_cast<unsigned>(move)) & 1U) == 0) continue;
      const auto next = static_cast<std::uint32_t>(
          geometry.index(here + offsets[static_cast<std::size_t>(move)]));
      const double total = cost + state_cost[next] + move_length[static_cast<std::size_t>(move)];
      if (total < field.cost[next]) {
        field.cost[next] = total;
        field.parent[next] = voxel;
        open.emplace(total, next);
      }
    }
  }
  return field;
}

std::vector<Index3> PlainField::path_to(const Index3& voxel) const {
  if (!geometry.contains(voxel)) return {};
  auto index = static_cast<std::uint32_t>(geometry.index(voxel));
  if (std::isinf(cost[index])) return {};
  std::vector<Index3> path;
  while (true) {
    path.push_back(geometry.voxel_of_index(index));
    if (parent[index] == index) break;
    index = parent[index];
  }
  return {path.rbegin(), path.rend()};
}

}  // namespace tava
