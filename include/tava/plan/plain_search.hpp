// The baselines of the risk-aware planner: a plain 26-connected Dijkstra over voxels, with an
// additive cost per step. With zero state costs and unit length weight it is the shortest
// path; with each state's risk as its cost it is the conventional additive state-risk planner
// that the paper compares against ([Xiao2020risk: the planner, Algorithm 2], Fig 4.7). It is also
// the performance reference of the min-risk field (same grid, same moves).
#pragma once

#include <cstdint>
#include <vector>

#include "tava/map/inflation.hpp"

namespace tava {

struct PlainField {
  GridGeometry geometry;
  Index3 start = Index3::Zero();
  std::vector<double> cost;           // per voxel; +infinity when unreachable
  std::vector<std::uint32_t> parent;  // per voxel: the previous voxel (the start: itself)
  std::size_t expanded = 0;
  // Start first; empty when unreachable.
  std::vector<Index3> path_to(const Index3& voxel) const;
};

// Step cost from u to its neighbour v: state_cost[v] + length_weight * |v - u| (metres).
// Moves follow the same corner rule as compute_risk_field. Throws InfeasibleError when the
// start is not free, std::invalid_argument when state_cost is not one per voxel.
PlainField plain_dijkstra(const InflatedMask& free, const Vec3& start,
                          const std::vector<double>& state_cost, double length_weight);

}  // namespace tava
