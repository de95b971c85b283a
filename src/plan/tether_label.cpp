#include "tether_label.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tava/core/point_text.hpp"
#include "tava/core/tether_coordinates.hpp"
#include "tava/map/ray_cast.hpp"
#include "tava/tether/contact_edge.hpp"
#include "tava/tether/wrap_margin.hpp"

namespace tava::plan_detail {

TetherLabels::TetherLabels(const VoxelMap& map, const Vec3& reel, const RiskSearchConfig& config,
                           std::size_t expected_facts)
    : map_(map),
      config_(config),
      // The same margin as plan_contacts, so the search and the planned path agree on relaxing.
      triangle_margin_(config.contacts.relax_margin),
      table_(std::bit_ceil(std::clamp(2 * expected_facts, kMinTableSize, kMaxInitialTableSize))),
      recent_(map.geometry().voxel_count(), RecentStep{}) {
  if (map.geometry().voxel_count() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("TetherLabels: the grid has too many voxels");
  }
  nodes_.push_back(AnchorNode{reel, kFreeSpace, 0, 0, 0.0});
}

Vec3 TetherLabels::center(std::size_t voxel) const {
  return map_.geometry().center(map_.geometry().voxel_of_index(voxel));
}

std::size_t TetherLabels::slot_of(std::uint64_t key, std::size_t mask) {
  return static_cast<std::size_t>((key * kHashMultiplier) >> 32U) & mask;
}

std::uint32_t TetherLabels::fact(std::uint32_t node, std::size_t voxel) {
  const std::uint64_t key = (static_cast<std::uint64_t>(node) << 32U) | voxel;
  const std::size_t mask = table_.size() - 1;
  for (std::size_t at = slot_of(key, mask);; at = (at + 1) & mask) {
    Slot& slot = table_[at];
    if (slot.key == key) return slot.fact;
    if (slot.key != kEmptyKey) continue;
    const auto added = static_cast<std::uint32_t>(facts_.size());
    facts_.push_back(Fact{});
    facts_.back().node = node;
    slot = {key, added};
    if (2 * facts_.size() > table_.size()) grow_table();
    return added;
  }
}

void TetherLabels::grow_table() {
  std::vector<Slot> old(2 * table_.size());
  old.swap(table_);
  const std::size_t mask = table_.size() - 1;
  for (const Slot& slot : old) {
    if (slot.key == kEmptyKey) continue;
    std::size_t at = slot_of(slot.key, mask);
    while (table_[at].key != kEmptyKey) at = (at + 1) & mask;
    table_[at] = slot;
  }
}

bool TetherLabels::sees(std::uint32_t node, std::size_t voxel) {
  const std::uint32_t at = fact(node, voxel);
  if (facts_[at].sight < 0) {
    facts_[at].sight = line_of_sight(map_, nodes_[node].point, center(voxel)).clear ? 1 : 0;
  }
  return facts_[at].sight == 1;
}

bool TetherLabels::relaxes(std::uint32_t node, std::size_t voxel) {
  const std::uint32_t at = fact(node, voxel);
  if (facts_[at].relax < 0) {
    const std::uint32_t below = nodes_[node].below;
    const bool relaxed =
        sees(below, voxel) && !obstacle_in_triangle(map_, nodes_[below].point, nodes_[node].point,
                                                    center(voxel), triangle_margin_);
    facts_[at].relax = relaxed ? 1 : 0;  // `at` stays valid: indices survive growth
  }
  return facts_[at].relax == 1;
}

std::uint32_t TetherLabels::relax_all(std::uint32_t node, std::size_t voxel) {
  while (nodes_[node].contacts > 0 && relaxes(node, voxel)) node = nodes_[node].below;
  return node;
}

std::uint32_t TetherLabels::intern(const Vec3& point, ObjectId object, std::uint32_t below) {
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

std::optional<std::uint32_t> TetherLabels::wrap(std::uint32_t node, std::size_t from,
                                                std::size_t to) {
  const GrazingContact contact =
      find_grazing_contact(map_, nodes_[node].point, center(from), center(to),
                           config_.contacts.graze_tolerance, config_.contacts.contact_offset);
  if (contact.object == kFreeSpace || !map_.object(contact.object).tether_contact_allowed ||
      static_cast<int>(nodes_[node].contacts) + 1 > config_.contacts.max_contacts) {
    return std::nullopt;
  }
  if (config_.contacts.clearance != nullptr &&
      config_.contacts.clearance->violated_by(nodes_[node].point, contact.point, true) !=
          kFreeSpace) {
    return std::nullopt;
  }
  if (!placeable(map_, {nodes_[node].point, nodes_[node].object}, {contact.point, contact.object},
                 {config_.contacts.edge_end_margin, config_.contacts.level_edge_contacts})) {
    return std::nullopt;
  }
  const std::uint32_t wrapped = intern(contact.point, contact.object, node);
  if (!sees(wrapped, to)) return std::nullopt;  // a second wrap within one step
  return wrapped;
}

std::optional<std::uint32_t> TetherLabels::step(std::uint32_t node, std::size_t from,
                                                std::size_t to, TetherState& tether) {
  if (!config_.traverse_aware) {
    tether = tether_at(node, to);
    return node;
  }
  // Relax: the anchor below sees the new state and nothing is wrapped in between.
  node = relax_all(node, to);
  // Wrap: the free segment lost sight of the new state.
  if (!sees(node, to)) {
    const std::optional<std::uint32_t> wrapped = wrap(node, from, to);
    if (!wrapped) return std::nullopt;
    node = *wrapped;
  }
  tether = tether_at(node, to);
  if (!tether_allowed(node, to, tether)) return std::nullopt;
  return node;
}

std::optional<std::string> TetherLabels::start_problem(std::size_t voxel) const {
  if (!config_.traverse_aware) return std::nullopt;
  const Vec3 start = center(voxel);
  if (const LineOfSight sight = line_of_sight(map_, nodes_[0].point, start); !sight) {
    return fmt::format(
        "the reel at {} does not see the start {} ('{}' is in between): plan from a point the "
        "tether reaches straight from the reel",
        describe_point(nodes_[0].point), describe_point(start),
        map_.object(sight.blocker.object).name);
  }
  const TetherState tether = tether_at(0, voxel);
  if (tether.length > config_.contacts.max_tether_length) {
    return fmt::format("the start {} needs {:.2f} m of tether; the reel holds {:.2f} m",
                       describe_point(start), tether.length, config_.contacts.max_tether_length);
  }
  if (config_.contacts.clearance != nullptr) {
    if (const ObjectId object = config_.contacts.clearance->violated_by(nodes_[0].point, start);
        object != kFreeSpace) {
      return fmt::format(
          "the tether from the reel to the start {} passes within {} m of '{}', which does not "
          "allow tether contact",
          describe_point(start), config_.contacts.clearance->margin(), map_.object(object).name);
    }
  }
  if (const WrapMargin* rule = config_.contacts.wrap_margin) {
    if (const std::optional<WanderContact> edge = rule->violated_by(nodes_[0].point, start)) {
      return fmt::format("at the start {}, {}", describe_point(start), rule->describe(*edge));
    }
  }
  return std::nullopt;
}

bool TetherLabels::tether_allowed(std::uint32_t node, std::size_t voxel,
                                  const TetherState& tether) const {
  if (!config_.traverse_aware) return true;
  if (tether.length > config_.contacts.max_tether_length) return false;
  const Vec3 end = center(voxel);
  if (config_.contacts.clearance != nullptr &&
      config_.contacts.clearance->violated_by(nodes_[node].point, end) != kFreeSpace) {
    return false;
  }
  return config_.contacts.wrap_margin == nullptr ||
         !config_.contacts.wrap_margin->violated_by(nodes_[node].point, end);
}

TetherLabels::Outcome TetherLabels::finish(std::uint32_t node, std::size_t voxel,
                                           const StepCostModel& costs) const {
  const TetherState tether = tether_at(node, voxel);
  if (!tether_allowed(node, voxel, tether)) return {};
  return {node, costs.traverse_cost(tether)};
}

const TetherLabels::Outcome& TetherLabels::cached_step(std::uint32_t node, std::size_t from,
                                                       std::size_t to, int move,
                                                       const StepCostModel& costs) {
  RecentStep& recent = recent_.at(to);
  if (recent.node == node) return recent.outcome;
  const std::uint32_t at = fact(node, to);
  if (facts_[at].outcome.node == kUncomputed) {
    if (!config_.traverse_aware) {
      facts_[at].outcome = finish(node, to, costs);
    } else {
      const std::uint32_t relaxed = relax_all(node, to);
      if (sees(relaxed, to)) {
        facts_[at].outcome = finish(relaxed, to, costs);
      } else {
        facts_[at].outcome.node = kWraps;
        facts_[at].relaxed = relaxed;
        facts_[at].wrap_block = static_cast<std::uint32_t>(wrap_outcomes_.size() / kMoveCount);
        wrap_outcomes_.resize(wrap_outcomes_.size() + kMoveCount, Outcome{kUncomputed, 0.0});
      }
    }
  }
  if (facts_[at].outcome.node != kWraps) {
    recent = {node, facts_[at].outcome};
    return recent.outcome;
  }
  const std::size_t slot =
      static_cast<std::size_t>(facts_[at].wrap_block) * kMoveCount + static_cast<std::size_t>(move);
  if (wrap_outcomes_[slot].node == kUncomputed) {
    const std::optional<std::uint32_t> wrapped = wrap(facts_[at].relaxed, from, to);
    wrap_outcomes_[slot] = wrapped ? finish(*wrapped, to, costs) : Outcome{};
  }
  return wrap_outcomes_[slot];
}

TetherState TetherLabels::tether_at(std::uint32_t node, std::size_t voxel) const {
  const AnchorNode& anchor = nodes_[node];
  const TetherCoordinates free = to_tether(center(voxel) - anchor.point);
  return {anchor.static_length + free.length, anchor.contacts, free.elevation};
}

}  // namespace tava::plan_detail
