#include "risk_search_reference.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include "allowed_moves.hpp"
#include "search_inputs.hpp"
#include "tava/core/error.hpp"
#include "tava/core/tether_coordinates.hpp"
#include "tava/map/ray_cast.hpp"
#include "tava/tether/contact_edge.hpp"
#include "tava/tether/wrap_margin.hpp"

namespace tava::plan_detail::reference {
namespace {

constexpr int kComponents = kMoveCount + 1;
constexpr double kUnreached = std::numeric_limits<double>::infinity();
using AnchorNode = RiskField::AnchorNode;

// The tether label as the first version stepped it: relax, wrap, length check, every time.
class Labels {
 public:
  Labels(const VoxelMap& map, const Vec3& reel, const RiskSearchConfig& config)
      : map_(map), config_(config) {
    nodes_.push_back(AnchorNode{reel, kFreeSpace, 0, 0, 0.0});
  }

  std::optional<std::uint32_t> step(std::uint32_t node, std::size_t from, std::size_t to,
                                    TetherState& tether) {
    if (!config_.traverse_aware) {
      tether = tether_at(node, to);
      return node;
    }
    const Vec3 target = center(to);
    while (nodes_[node].contacts > 0 && relaxes(node, to)) node = nodes_[node].below;
    if (!sees(node, to)) {
      const GrazingContact contact =
          find_grazing_contact(map_, nodes_[node].point, center(from), target,
                               config_.contacts.graze_tolerance, config_.contacts.contact_offset);
      if (contact.object == kFreeSpace || !map_.object(contact.object).tether_contact_allowed ||
          static_cast<int>(nodes_[node].contacts) + 1 > config_.contacts.max_contacts) {
        return std::nullopt;
      }
      if (!keeps_clearance(nodes_[node].point, contact.point, true) ||
          !placeable(map_, {nodes_[node].point, nodes_[node].object},
                     {contact.point, contact.object},
                     {config_.contacts.edge_end_margin, config_.contacts.level_edge_contacts})) {
        return std::nullopt;
      }
      const std::uint32_t wrapped = intern(contact.point, contact.object, node);
      if (!sees(wrapped, to)) return std::nullopt;
      node = wrapped;
    }
    tether = tether_at(node, to);
    if (tether.length > config_.contacts.max_tether_length) return std::nullopt;
    if (!keeps_clearance(nodes_[node].point, target, false) ||
        !keeps_wrap_margin(nodes_[node].point, to)) {
      return std::nullopt;
    }
    return node;
  }

  // Whether a path may start at `voxel` with the reel's straight tether.
  bool may_start(std::size_t voxel) {
    if (!config_.traverse_aware) return true;
    return sees(0, voxel) && tether_at(0, voxel).length <= config_.contacts.max_tether_length &&
           keeps_clearance(nodes_[0].point, center(voxel), false) &&
           keeps_wrap_margin(nodes_[0].point, voxel);
  }

  TetherState tether_at(std::uint32_t node, std::size_t voxel) const {
    const AnchorNode& anchor = nodes_[node];
    const TetherCoordinates free = to_tether(center(voxel) - anchor.point);
    return {anchor.static_length + free.length, anchor.contacts, free.elevation};
  }

  std::size_t node_count() const { return nodes_.size(); }

 private:
  static std::uint64_t key(std::uint32_t node, std::size_t voxel) {
    return (static_cast<std::uint64_t>(node) << 40U) | voxel;
  }
  Vec3 center(std::size_t voxel) const {
    return map_.geometry().center(map_.geometry().voxel_of_index(voxel));
  }
  bool sees(std::uint32_t node, std::size_t voxel) {
    const auto [found, added] = sight_.try_emplace(key(node, voxel), false);
    if (added) found->second = line_of_sight(map_, nodes_[node].point, center(voxel)).clear;
    return found->second;
  }
  bool relaxes(std::uint32_t node, std::size_t voxel) {
    const auto found = relax_.find(key(node, voxel));
    if (found != relax_.end()) return found->second;
    const std::uint32_t below = nodes_[node].below;
    const bool relaxed =
        sees(below, voxel) && !obstacle_in_triangle(map_, nodes_[below].point, nodes_[node].point,
                                                    center(voxel), config_.contacts.relax_margin);
    relax_.emplace(key(node, voxel), relaxed);
    return relaxed;
  }
  bool keeps_clearance(const Vec3& anchor, const Vec3& end, bool end_is_anchor) const {
    return config_.contacts.clearance == nullptr ||
           config_.contacts.clearance->violated_by(anchor, end, end_is_anchor) == kFreeSpace;
  }
  bool keeps_wrap_margin(const Vec3& anchor, std::size_t voxel) const {
    return config_.contacts.wrap_margin == nullptr ||
           !config_.contacts.wrap_margin->violated_by(anchor, center(voxel));
  }
  std::uint32_t intern(const Vec3& point, ObjectId object, std::uint32_t below) {
    const std::array<std::int64_t, 4> key = {below, std::bit_cast<std::int64_t>(point.x()),
                                             std::bit_cast<std::int64_t>(point.y()),
                                             std::bit_cast<std::int64_t>(point.z())};
    const auto found = interned_.find(key);
    if (found != interned_.end()) return found->second;
    const AnchorNode& under = nodes_[below];
    const auto id = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(AnchorNode{point, object, below, under.contacts + 1,
                                under.static_length + (point - under.point).norm()});
    interned_.emplace(key, id);
    return id;
  }

  const VoxelMap& map_;
  RiskSearchConfig config_;
  std::vector<AnchorNode> nodes_;
  std::unordered_map<std::uint64_t, bool> sight_;
  std::unordered_map<std::uint64_t, bool> relax_;
  std::map<std::array<std::int64_t, 4>, std::uint32_t> interned_;
};

}  // namespace

ReferenceField reference_risk_field(const VoxelMap& map, const InflatedMask& free, const Vec3& reel,
                                    const Vec3& start, const StepCostModel& costs,
                                    const RiskSearchConfig& config) {
  const GridGeometry& geometry = map.geometry();
  const std::size_t start_index =
      plan_detail::checked_start_index(map, free, start, "reference_risk_field");
  const std::size_t voxel_count = geometry.voxel_count();
  // Locale and action terms do not depend on the path: computed once, as the first version did.
  const std::vector<double> locale = plan_detail::locale_costs(free, costs);
  std::vector<double> action(static_cast<std::size_t>(kComponents * kMoveCount));
  for (int previous = 0; previous < kComponents; ++previous) {
    for (int move = 0; move < kMoveCount; ++move) {
      action[static_cast<std::size_t>(previous * kMoveCount + move)] =
          costs.action_cost(previous, move);
    }
  }
  const std::vector<std::uint32_t> allowed = allowed_moves(free);
  const auto& offsets = move_offsets();
  const double max_cost = -std::log1p(-config.max_risk);

  std::vector<double> cost(voxel_count * kComponents, kUnreached);
  std::vector<std::uint32_t> anchor(voxel_count * kComponents, 0);
  std::vector<std::uint8_t> closed(voxel_count * kComponents, 0);
  Labels labels(map, reel, config);
  ReferenceField field;

  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto start_component = static_cast<std::uint32_t>(start_index * kComponents + kNoMove);
  const double start_cost =
      locale[start_index] + costs.traverse_cost(labels.tether_at(0, start_index));
  if (!(start_cost <= max_cost)) throw InfeasibleError("the start itself is too risky");
  if (!labels.may_start(start_index)) {
    throw InfeasibleError("the reel's straight tether does not reach the start");
  }
  cost[start_component] = start_cost;
  open.emplace(start_cost, start_component);
  while (!open.empty()) {
    const auto [here_cost, component] = open.top();
    open.pop();
    if (closed[component] != 0) continue;
    closed[component] = 1;
    ++field.expanded;
    const std::size_t voxel = component / kComponents;
    const int incoming = static_cast<int>(component % kComponents);
    const Index3 here = geometry.voxel_of_index(voxel);
    for (int move = 0; move < kMoveCount; ++move) {
      if (((allowed[voxel] >> static_cast<unsigned>(move)) & 1U) == 0) continue;
      const std::size_t next = geometry.index(here + offsets[static_cast<std::size_t>(move)]);
      const auto next_component = static_cast<std::uint32_t>(next * kComponents + move);
      if (closed[next_component] != 0) continue;
      const double bound =
          here_cost + action[static_cast<std::size_t>(incoming * kMoveCount + move)] + locale[next];
      if (!(bound < cost[next_component]) || bound > max_cost) continue;
      TetherState tether;
      const std::optional<std::uint32_t> next_node =
          labels.step(anchor[component], voxel, next, tether);
      if (!next_node) continue;
      const double total = bound + costs.traverse_cost(tether);
      if (total < cost[next_component] && total <= max_cost) {
        cost[next_component] = total;
        anchor[next_component] = *next_node;
        open.emplace(total, next_component);
      }
    }
  }
  field.voxel_cost.assign(voxel_count, kUnreached);
  for (std::size_t index = 0; index < voxel_count; ++index) {
    for (int n = 0; n < kComponents; ++n) {
      field.voxel_cost[index] = std::min(field.voxel_cost[index], cost[index * kComponents + n]);
    }
  }
  field.anchors = labels.node_count();
  return field;
}

}  // namespace tava::plan_detail::reference
