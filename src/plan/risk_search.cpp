#include "tava/plan/risk_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <stdexcept>

#include "allowed_moves.hpp"
#include "tava/core/error.hpp"
#include "tether_label.hpp"

namespace tava {

namespace {

constexpr int kComponents = kMoveCount + 1;  // one per incoming move, plus "started here"
constexpr double kUnreached = std::numeric_limits<double>::infinity();

}  // namespace

class RiskSearch {
 public:
  static RiskField run(const VoxelMap& map, const InflatedMask& free, const Vec3& reel,
                       const Vec3& start, const StepCostModel& costs,
                       const RiskSearchConfig& config);
};

RiskField RiskSearch::run(const VoxelMap& map, const InflatedMask& free, const Vec3& reel,
                          const Vec3& start, const StepCostModel& costs,
                          const RiskSearchConfig& config) {
  const GridGeometry& geometry = map.geometry();
  if (free.geometry.dims != geometry.dims || free.blocked.size() != geometry.voxel_count()) {
    throw std::invalid_argument("compute_risk_field: the free mask is not on the map's grid");
  }
  const std::optional<Index3> start_voxel = geometry.voxel_containing(start);
  if (!start_voxel) throw InfeasibleError("the start lies outside the map");
  const std::size_t start_index = geometry.index(*start_voxel);
  if (free.blocked[start_index] != 0) {
    throw InfeasibleError("the start lies in an obstacle or within the UAV's radius of one");
  }

  const std::size_t voxel_count = geometry.voxel_count();
  // Locale and action terms do not depend on the path: compute them once.
  std::vector<double> locale(voxel_count, kUnreached);
  for (std::size_t index = 0; index < voxel_count; ++index) {
    if (free.blocked[index] == 0) locale[index] = costs.locale_cost(index);
  }
  std::array<std::array<double, kMoveCount>, kComponents> action{};
  for (int previous = 0; previous < kComponents; ++previous) {
    for (int move = 0; move < kMoveCount; ++move) {
      action[static_cast<std::size_t>(previous)][static_cast<std::size_t>(move)] =
          costs.action_cost(previous, move);
    }
  }
  const std::vector<std::uint32_t> allowed = plan_detail::allowed_moves(free);
  const auto& offsets = move_offsets();
  const double max_cost = -std::log1p(-config.max_risk);

  RiskField field;
  field.geometry_ = geometry;
  field.start_ = *start_voxel;
  field.cost_.assign(voxel_count * kComponents, kUnreached);
  field.parent_.assign(voxel_count * kComponents, 0);
  field.anchor_.assign(voxel_count * kComponents, 0);
  std::vector<std::uint8_t> closed(voxel_count * kComponents, 0);
  plan_detail::TetherLabels labels(map, reel, config);

  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto start_component = static_cast<std::uint32_t>(start_index * kComponents + kNoMove);
  const double start_cost =
      locale[start_index] + costs.traverse_cost(labels.tether_at(0, start_index));
  if (!(start_cost <= max_cost)) throw InfeasibleError("the start itself is too risky");
  field.cost_[start_component] = start_cost;
  field.parent_[start_component] = start_component;
  open.emplace(start_cost, start_component);

  while (!open.empty()) {
    const auto [cost, component] = open.top();
    open.pop();
    if (closed[component] != 0) continue;
    closed[component] = 1;
    ++field.expanded_;
    const std::size_t voxel = component / kComponents;
    const auto incoming = static_cast<std::size_t>(component % kComponents);
    const std::uint32_t node = field.anchor_[component];
    const Index3 here = geometry.voxel_of_index(voxel);
    const std::uint32_t moves = allowed[voxel];
    for (int move = 0; move < kMoveCount; ++move) {
      if (((moves >> static_cast<unsigned>(move)) & 1U) == 0) continue;
      const std::size_t next = geometry.index(here + offsets[static_cast<std::size_t>(move)]);
      const auto next_component = static_cast<std::uint32_t>(next * kComponents + move);
      if (closed[next_component] != 0) continue;
      // Traverse terms are >= 0: skip the label work when even without them it is no better.
      const double bound = cost + action[incoming][static_cast<std::size_t>(move)] + locale[next];
      if (!(bound < field.cost_[next_component]) || bound > max_cost) continue;
      TetherState tether;
      const std::optional<std::uint32_t> next_node = labels.step(node, voxel, next, tether);
      if (!next_node) continue;
      const double total = bound + costs.traverse_cost(tether);
      if (total < field.cost_[next_component] && total <= max_cost) {
        field.cost_[next_component] = total;
        field.parent_[next_component] = component;
        field.anchor_[next_component] = *next_node;
        open.emplace(total, next_component);
      }
    }
  }
  field.anchors_ = labels.release_nodes();
  return field;
}

RiskField compute_risk_field(const VoxelMap& map, const InflatedMask& free, const Vec3& reel,
                             const Vec3& start, const StepCostModel& costs,
                             const RiskSearchConfig& config) {
  return RiskSearch::run(map, free, reel, start, costs, config);
}

std::optional<double> RiskField::risk_at(const Index3& voxel) const {
  if (!geometry_.contains(voxel)) return std::nullopt;
  const std::size_t base = geometry_.index(voxel) * kComponents;
  double best = kUnreached;
  for (int n = 0; n < kComponents; ++n) best = std::min(best, cost_[base + n]);
  if (best == kUnreached) return std::nullopt;
  return -std::expm1(-best);
}

std::size_t RiskField::reached_voxel_count() const {
  std::size_t reached = 0;
  for (std::size_t base = 0; base < cost_.size(); base += kComponents) {
    for (int n = 0; n < kComponents; ++n) {
      if (cost_[base + n] != kUnreached) {
        ++reached;
        break;
      }
    }
  }
  return reached;
}

std::vector<FieldState> RiskField::path_to(const Index3& voxel) const {
  if (!geometry_.contains(voxel)) return {};
  const std::size_t base = geometry_.index(voxel) * kComponents;
  std::size_t best = base;
  for (int n = 1; n < kComponents; ++n) {
    if (cost_[base + n] < cost_[best]) best = base + n;
  }
  if (cost_[best] == kUnreached) return {};
  std::vector<FieldState> states;
  auto component = static_cast<std::uint32_t>(best);
  while (true) {
    const std::size_t index = component / kComponents;
    FieldState state;
    state.voxel = geometry_.voxel_of_index(index);
    state.position = geometry_.center(state.voxel);
    state.incoming_move = static_cast<int>(component % kComponents);
    state.risk = -std::expm1(-cost_[component]);
    const AnchorNode& anchor = anchors_[anchor_[component]];
    const TetherCoordinates free = to_tether(state.position - anchor.point);
    state.tether = {anchor.static_length + free.length, anchor.contacts, free.elevation};
    state.anchor = anchor.point;
    states.push_back(state);
    if (parent_[component] == component) break;
    component = parent_[component];
  }
  return {states.rbegin(), states.rend()};
}

double path_cost(const VoxelMap& map, const Vec3& reel, const std::vector<Index3>& voxels,
                 const StepCostModel& costs, const RiskSearchConfig& config) {
  if (voxels.empty()) throw std::invalid_argument("path_cost: empty path");
  const GridGeometry& geometry = map.geometry();
  const auto& offsets = move_offsets();
  plan_detail::TetherLabels labels(map, reel, config);
  std::uint32_t node = 0;
  std::size_t previous_index = geometry.index(voxels.front());
  double total =
      costs.locale_cost(previous_index) + costs.traverse_cost(labels.tether_at(0, previous_index));
  int previous_move = kNoMove;
  for (std::size_t n = 1; n < voxels.size(); ++n) {
    const Index3 offset = voxels[n] - voxels[n - 1];
    int move = -1;
    for (int m = 0; m < kMoveCount; ++m) {
      if (offsets[static_cast<std::size_t>(m)] == offset) move = m;
    }
    if (move < 0) throw std::invalid_argument("path_cost: consecutive voxels are not neighbours");
    const std::size_t index = geometry.index(voxels[n]);
    TetherState tether;
    const std::optional<std::uint32_t> next = labels.step(node, previous_index, index, tether);
    if (!next) return kUnreached;
    node = *next;
    total += costs.action_cost(previous_move, move) + costs.locale_cost(index) +
             costs.traverse_cost(tether);
    previous_move = move;
    previous_index = index;
  }
  return total;
}

}  // namespace tava
