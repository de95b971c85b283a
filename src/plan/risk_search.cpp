#include "tava/plan/risk_search.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "allowed_moves.hpp"
#include "radix_heap.hpp"
#include "search_inputs.hpp"
#include "tava/core/error.hpp"
#include "tether_label.hpp"

namespace tava {

namespace {

constexpr int kComponents = kMoveCount + 1;  // one per incoming move, plus "started here"
constexpr double kUnreached = std::numeric_limits<double>::infinity();
constexpr auto kStartSlot = static_cast<std::size_t>(kNoMove);
// open_targets of a voxel not expanded yet: no move bit is this high (there are 26).
constexpr std::uint32_t kMovesUnknown = std::uint32_t{1} << 31U;

// The flat index change of each move on `geometry`'s grid.
std::array<std::ptrdiff_t, kMoveCount> flat_steps(const GridGeometry& geometry) {
  std::array<std::ptrdiff_t, kMoveCount> steps{};
  for (int move = 0; move < kMoveCount; ++move) {
    const Index3& offset = move_offsets()[static_cast<std::size_t>(move)];
    steps[static_cast<std::size_t>(move)] =
        (static_cast<std::ptrdiff_t>(offset.x()) * geometry.dims.y() + offset.y()) *
            geometry.dims.z() +
        offset.z();
  }
  return steps;
}

// The field's layout: the component of voxel v entered by move m (< kNoMove) lies at slot
// (v - step(m)) * kComponents + m, beside the other components that voxel v - step(m)
// relaxes; the start's component "started here" at v * kComponents + kNoMove.
std::size_t slot_of(std::size_t voxel, std::size_t incoming,
                    const std::array<std::ptrdiff_t, kMoveCount>& steps) {
  if (incoming == kStartSlot) return voxel * kComponents + kStartSlot;
  return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(voxel) - steps[incoming]) *
             kComponents +
         incoming;
}

// The voxel a slot's component lies in.
std::size_t voxel_of_slot(std::size_t slot, const std::array<std::ptrdiff_t, kMoveCount>& steps) {
  const std::size_t incoming = slot % kComponents;
  const std::size_t from = slot / kComponents;
  if (incoming == kStartSlot) return from;
  return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(from) + steps[incoming]);
}

// Per voxel, a lower bound of the cost from it to `goal`: every move costs at least its
// cheapest action cost, which grows with its length, so c * (straight distance) with c the
// least action cost per metre over all moves never overestimates, and it is consistent (a
// move costs at least the drop in the bound). c is shrunk by kBoundMargin so that rounding
// cannot make the keys decrease along a path. Empty without a goal, or when some move costs
// nothing (no bound but 0).
std::vector<double> lower_bounds_to_goal(
    const GridGeometry& geometry, const std::optional<Index3>& goal,
    const std::array<std::array<double, kMoveCount>, kComponents>& action) {
  constexpr double kBoundMargin = 1e-9;
  if (!goal || !geometry.contains(*goal)) return {};
  double per_metre = std::numeric_limits<double>::infinity();
  for (int move = 0; move < kMoveCount; ++move) {
    const double length =
        move_offsets()[static_cast<std::size_t>(move)].cast<double>().norm() * geometry.resolution;
    for (int previous = 0; previous < kComponents; ++previous) {
      per_metre = std::min(
          per_metre,
          action[static_cast<std::size_t>(previous)][static_cast<std::size_t>(move)] / length);
    }
  }
  per_metre *= 1.0 - kBoundMargin;
  if (!(per_metre > 0.0) || !std::isfinite(per_metre)) return {};
  const Vec3 target = geometry.center(*goal);
  std::vector<double> bounds(geometry.voxel_count());
  for (std::size_t index = 0; index < bounds.size(); ++index) {
    bounds[index] = per_metre * (geometry.center(geometry.voxel_of_index(index)) - target).norm();
  }
  return bounds;
}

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
  const std::size_t start_index =
      plan_detail::checked_start_index(map, free, start, "compute_risk_field");
  const std::size_t voxel_count = geometry.voxel_count();
  // Locale and action terms do not depend on the path: compute them once.
  const std::vector<double> locale = plan_detail::locale_costs(free, costs);
  std::array<std::array<double, kMoveCount>, kComponents> action{};
  for (int previous = 0; previous < kComponents; ++previous) {
    for (int move = 0; move < kMoveCount; ++move) {
      action[static_cast<std::size_t>(previous)][static_cast<std::size_t>(move)] =
          costs.action_cost(previous, move);
    }
  }
  // An allowed move never leaves the grid, so its flat index change finds the neighbour.
  const std::array<std::ptrdiff_t, kMoveCount> flat_step = flat_steps(geometry);
  const double max_cost = -std::log1p(-config.max_risk);
  const std::vector<double> remaining = lower_bounds_to_goal(geometry, config.goal, action);
  const auto key_of = [&remaining](double cost, std::size_t voxel) {
    return remaining.empty() ? cost : cost + remaining[voxel];
  };

  // Slots (see slot_of) put the components that one voxel's expansions relax side by side,
  // so each expansion reads one short run of memory instead of 26 voxels' components.
  // `open_targets` has bit m of a voxel set while the component it reaches by move m is not
  // expanded yet: its expansions skip the closed ones without touching them.
  const std::size_t component_count = voxel_count * kComponents;
  RiskField field;
  field.geometry_ = geometry;
  field.start_ = geometry.voxel_of_index(start_index);
  field.cost_ = PagedArray<double, RiskField::kPage>(component_count, kUnreached);
  field.parent_ = PagedArray<std::uint32_t, RiskField::kPage>(component_count, 0);
  field.anchor_ = PagedArray<std::uint32_t, RiskField::kPage>(component_count, 0);
  // A voxel's allowed moves are worked out when it is first expanded (kMovesUnknown until
  // then), not for the whole grid up front.
  std::vector<std::uint32_t> open_targets(voxel_count, kMovesUnknown);
  bool start_open = true;
  // A search that may stop early starts its label table small; the full field makes a few
  // records per voxel, so it starts at that size and does not regrow it.
  plan_detail::TetherLabels labels(map, reel, config,
                                   config.on_settled
                                       ? plan_detail::TetherLabels::kInitialFacts
                                       : plan_detail::TetherLabels::kFactsPerVoxel * voxel_count);

  if (const std::optional<std::string> problem = labels.start_problem(start_index)) {
    throw InfeasibleError(*problem);
  }

  // Pops in (cost, component) order, as std::priority_queue over the pair did: ties between
  // equal costs go to the smaller component, so the field does not depend on the heap.
  plan_detail::RadixHeap open;
  const auto start_component = static_cast<std::uint32_t>(start_index * kComponents + kNoMove);
  const double start_cost =
      locale[start_index] + costs.traverse_cost(labels.tether_at(0, start_index));
  if (!(start_cost <= max_cost)) {
    throw InfeasibleError(
        fmt::format("the start itself is too risky: its risk {:.4g} exceeds "
                    "the risk cap max_risk={}",
                    -std::expm1(-start_cost), config.max_risk));
  }
  const std::size_t start_slot = slot_of(start_index, kStartSlot, flat_step);
  field.cost_.at(start_slot) = start_cost;
  field.parent_.at(start_slot) = static_cast<std::uint32_t>(start_slot);
  open.push(key_of(start_cost, start_index), start_component);

  // Which voxels were settled; with a settle hook, the cost at which it asked to stop.
  const bool watch_settled = static_cast<bool>(config.on_settled);
  std::vector<std::uint8_t> settled(voxel_count, 0);
  bool stopping = false;
  double stop_key = kUnreached;

  while (!open.empty()) {
    const plan_detail::RadixHeap::Entry top = open.pop();
    // Stopping: every component of key <= stop_key is expanded, so each settled voxel's
    // components of its minimum cost are all final and its best one is the full field's.
    if (stopping && top.cost > stop_key) break;
    const std::uint32_t component = top.component;
    const std::size_t voxel = component / kComponents;
    const auto incoming = static_cast<std::size_t>(component % kComponents);
    const std::size_t slot = slot_of(voxel, incoming, flat_step);
    // The key is the cost (plus, toward a goal, the voxel's bound, which is the same for all
    // its entries): the first entry of a component popped holds its least cost.
    const double cost = remaining.empty() ? top.cost : field.cost_.get(slot);
    if (incoming == kStartSlot) {
      if (!start_open) continue;
      start_open = false;
    } else {
      std::uint32_t& targets = open_targets[slot / kComponents];
      const std::uint32_t bit = 1U << static_cast<unsigned>(incoming);
      if ((targets & bit) == 0) continue;  // expanded already: a stale entry
      targets &= ~bit;
    }
    if (settled[voxel] == 0) {
      settled[voxel] = 1;
      ++field.reached_;
      if (watch_settled && !stopping && !config.on_settled(voxel, cost)) {
        stopping = true;
        stop_key = top.cost;
      }
      // Asked to stop from another thread: end now, the voxels not settled unreachable.
      if (config.stop != nullptr && config.stop->load(std::memory_order_relaxed)) {
        stopping = true;
        break;
      }
    }
    ++field.expanded_;
    const std::uint32_t node = top.payload;  // field.anchor_[slot], without the memory access
    const std::array<double, kMoveCount>& action_after = action[incoming];
    const std::size_t first_target = voxel * kComponents;
    std::uint32_t& voxel_targets = open_targets[voxel];
    if (voxel_targets == kMovesUnknown) {
      voxel_targets = plan_detail::allowed_moves_of(free, voxel);
    }
    // The voxel's 27 slots lie in one page: one lookup for all its targets.
    double* const target_costs = field.cost_.run(first_target);
    for (std::uint32_t moves = voxel_targets; moves != 0; moves &= moves - 1) {
      const auto move = static_cast<std::size_t>(std::countr_zero(moves));
      const auto next =
          static_cast<std::size_t>(static_cast<std::ptrdiff_t>(voxel) + flat_step[move]);
      double& target_cost = target_costs[move];
      // Traverse terms are >= 0: skip the label work when even without them it is no better.
      const double bound = cost + action_after[move] + locale[next];
      if (!(bound < target_cost)) continue;
      if (bound > max_cost) {
        field.capped_ += std::isfinite(bound) ? 1 : 0;  // +inf: may not be entered at all
        continue;
      }
      const plan_detail::TetherLabels::Outcome& step =
          labels.cached_step(node, voxel, next, static_cast<int>(move), costs);
      if (step.node == plan_detail::TetherLabels::kRejected) continue;
      const double total = bound + step.traverse;
      if (total < target_cost && total > max_cost && std::isfinite(total)) ++field.capped_;
      if (total < target_cost && total <= max_cost) {
        target_cost = total;
        field.parent_.at(first_target + move) = static_cast<std::uint32_t>(slot);
        field.anchor_.at(first_target + move) = step.node;
        open.push(key_of(total, next), static_cast<std::uint32_t>(next * kComponents + move),
                  step.node);
      }
    }
  }

  if (stopping) {
    // The components not expanded may hold tentative costs: forget them, so the field
    // reports the voxels not settled as unreachable rather than with a wrong risk.
    for (std::size_t from = 0; from < voxel_count; ++from) {
      if (open_targets[from] == kMovesUnknown) continue;  // never expanded: wrote nothing
      for (std::uint32_t moves = open_targets[from]; moves != 0; moves &= moves - 1) {
        field.cost_.at(from * kComponents + static_cast<std::size_t>(std::countr_zero(moves))) =
            kUnreached;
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

namespace {

// The slot of voxel `voxel`'s component entered by `incoming`, or nothing when that move
// would come from outside the grid.
std::optional<std::size_t> component_slot(const GridGeometry& geometry, const Index3& voxel,
                                          int incoming) {
  if (incoming == kNoMove) return geometry.index(voxel) * kComponents + kStartSlot;
  const Index3 from = voxel - move_offsets()[static_cast<std::size_t>(incoming)];
  if (!geometry.contains(from)) return std::nullopt;
  return geometry.index(from) * kComponents + static_cast<std::size_t>(incoming);
}

// The slot of the voxel's least-cost component (the first of equal ones by incoming move),
// or nothing when none is reached.
template <typename Costs>
std::optional<std::size_t> best_slot(const GridGeometry& geometry, const Costs& cost,
                                     const Index3& voxel) {
  std::optional<std::size_t> best;
  for (int incoming = 0; incoming < kComponents; ++incoming) {
    const std::optional<std::size_t> slot = component_slot(geometry, voxel, incoming);
    if (slot && (!best || cost.get(*slot) < cost.get(*best))) best = slot;
  }
  if (!best || cost.get(*best) == kUnreached) return std::nullopt;
  return best;
}

}  // namespace

std::optional<double> RiskField::risk_at(const Index3& voxel) const {
  if (!geometry_.contains(voxel)) return std::nullopt;
  const std::optional<std::size_t> best = best_slot(geometry_, cost_, voxel);
  if (!best) return std::nullopt;
  return -std::expm1(-cost_.get(*best));
}

std::vector<FieldState> RiskField::path_to(const Index3& voxel) const {
  if (!geometry_.contains(voxel)) return {};
  const std::optional<std::size_t> best = best_slot(geometry_, cost_, voxel);
  if (!best) return {};
  const std::array<std::ptrdiff_t, kMoveCount> steps = flat_steps(geometry_);
  std::vector<FieldState> states;
  std::size_t slot = *best;
  while (true) {
    FieldState state;
    state.voxel = geometry_.voxel_of_index(voxel_of_slot(slot, steps));
    state.position = geometry_.center(state.voxel);
    state.incoming_move = static_cast<int>(slot % kComponents);
    state.risk = -std::expm1(-cost_.get(slot));
    const AnchorNode& anchor = anchors_[anchor_.get(slot)];
    const TetherCoordinates free = to_tether(state.position - anchor.point);
    state.tether = {anchor.static_length + free.length, anchor.contacts, free.elevation};
    state.anchor = anchor.point;
    states.push_back(state);
    if (parent_.get(slot) == slot) break;
    slot = parent_.get(slot);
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
  if (labels.start_problem(previous_index)) return kUnreached;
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

double path_length(const std::vector<FieldState>& path) {
  double length = 0.0;
  for (std::size_t n = 1; n < path.size(); ++n) {
    length += (path[n].position - path[n - 1].position).norm();
  }
  return length;
}

}  // namespace tava
