#include "tether_label.hpp"

#include <cmath>

#include "tava/core/tether_coordinates.hpp"
#include "tava/map/ray_cast.hpp"

namespace tava::plan_detail {

std::size_t TetherLabels::AnchorKeyHash::operator()(const AnchorKey& key) const {
  std::size_t hash = key.below;
  for (const std::int64_t part : {key.x, key.y, key.z}) {
    hash ^= std::hash<std::int64_t>{}(part) + 0x9e3779b97f4a7c15ULL + (hash << 6) + (hash >> 2);
  }
  return hash;
}

TetherLabels::TetherLabels(const VoxelMap& map, const Vec3& reel, const RiskSearchConfig& config)
    : map_(map),
      config_(config),
      // The same margin as plan_contacts, so the search and the planned path agree on relaxing.
      triangle_margin_(config.contacts.relax_margin),
      reel_sight_(map.geometry().voxel_count(), -1) {
  nodes_.push_back(AnchorNode{reel, kFreeSpace, 0, 0, 0.0});
}

bool TetherLabels::sees(std::uint32_t node, std::size_t voxel) {
  const auto look = [&] {
    return line_of_sight(map_, nodes_[node].point,
                         map_.geometry().center(map_.geometry().voxel_of_index(voxel)))
        .clear;
  };
  if (node == 0) {
    std::int8_t& cached = reel_sight_[voxel];
    if (cached < 0) cached = look() ? 1 : 0;
    return cached == 1;
  }
  const std::uint64_t key = (static_cast<std::uint64_t>(node) << 40U) | voxel;
  const auto found = sight_.find(key);
  if (found != sight_.end()) return found->second;
  const bool seen = look();
  sight_.emplace(key, seen);
  return seen;
}

std::uint32_t TetherLabels::intern(const Vec3& point, ObjectId object, std::uint32_t below) {
  const AnchorKey key{below, std::llround(point.x() * 1e4), std::llround(point.y() * 1e4),
                      std::llround(point.z() * 1e4)};
  const auto found = interned_.find(key);
  if (found != interned_.end()) return found->second;
  const AnchorNode& under = nodes_[below];
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back(AnchorNode{point, object, below, under.contacts + 1,
                              under.static_length + (point - under.point).norm()});
  interned_.emplace(key, id);
  return id;
}

bool TetherLabels::relaxes(std::uint32_t node, std::size_t voxel) {
  const std::uint64_t key = (static_cast<std::uint64_t>(node) << 40U) | voxel;
  const auto found = relax_.find(key);
  if (found != relax_.end()) return found->second;
  const std::uint32_t below = nodes_[node].below;
  const GridGeometry& geometry = map_.geometry();
  const bool relaxed =
      sees(below, voxel) &&
      !obstacle_in_triangle(map_, nodes_[below].point, nodes_[node].point,
                            geometry.center(geometry.voxel_of_index(voxel)), triangle_margin_);
  relax_.emplace(key, relaxed);
  return relaxed;
}

std::optional<std::uint32_t> TetherLabels::step(std::uint32_t node, std::size_t from,
                                                std::size_t to, TetherState& tether) {
  if (!config_.traverse_aware) {
    tether = tether_at(node, to);
    return node;
  }
  const GridGeometry& geometry = map_.geometry();
  const Vec3 target = geometry.center(geometry.voxel_of_index(to));
  // Relax: the anchor below sees the new state and nothing is wrapped in between.
  while (nodes_[node].contacts > 0 && relaxes(node, to)) node = nodes_[node].below;
  // Wrap: the free segment lost sight of the new state.
  if (!sees(node, to)) {
    const Vec3 source = geometry.center(geometry.voxel_of_index(from));
    const GrazingContact contact =
        find_grazing_contact(map_, nodes_[node].point, source, target,
                             config_.contacts.graze_tolerance, config_.contacts.contact_offset);
    if (contact.object == kFreeSpace || !map_.object(contact.object).tether_contact_allowed ||
        static_cast<int>(nodes_[node].contacts) + 1 > config_.contacts.max_contacts) {
      return std::nullopt;
    }
    const std::uint32_t wrapped = intern(contact.point, contact.object, node);
    if (!sees(wrapped, to)) return std::nullopt;  // a second wrap within one step
    node = wrapped;
  }
  tether = tether_at(node, to);
  if (tether.length > config_.contacts.max_tether_length) return std::nullopt;
  return node;
}

TetherState TetherLabels::tether_at(std::uint32_t node, std::size_t voxel) const {
  const GridGeometry& geometry = map_.geometry();
  const AnchorNode& anchor = nodes_[node];
  const TetherCoordinates free =
      to_tether(geometry.center(geometry.voxel_of_index(voxel)) - anchor.point);
  return {anchor.static_length + free.length, anchor.contacts, free.elevation};
}

}  // namespace tava::plan_detail
