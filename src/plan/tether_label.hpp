// The search label's tether: a persistent contact stack (a tree of anchors shared by every
// state) and the contact rule that moves a label one step, with cached line of sight.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "tava/plan/risk_search.hpp"

namespace tava::plan_detail {

using AnchorNode = RiskField::AnchorNode;

class TetherLabels {
 public:
  TetherLabels(const VoxelMap& map, const Vec3& reel, const RiskSearchConfig& config);

  // The label after stepping from voxel `from` (label `node`) to its neighbour `to`, or
  // nothing when the tether rule forbids the step (a forbidden or excess contact, a double
  // wrap within one step, or the tether too long). `tether` receives the tether at `to`.
  std::optional<std::uint32_t> step(std::uint32_t node, std::size_t from, std::size_t to,
                                    TetherState& tether);

  // The tether at voxel `voxel` with label `node`.
  TetherState tether_at(std::uint32_t node, std::size_t voxel) const;

  const std::vector<AnchorNode>& nodes() const { return nodes_; }
  std::vector<AnchorNode> release_nodes() { return std::move(nodes_); }

 private:
  bool sees(std::uint32_t node, std::size_t voxel);
  // Whether the anchor below `node` sees `voxel` with nothing wrapped in between (cached).
  bool relaxes(std::uint32_t node, std::size_t voxel);
  std::uint32_t intern(const Vec3& point, ObjectId object, std::uint32_t below);

  const VoxelMap& map_;
  RiskSearchConfig config_;
  double triangle_margin_;
  std::vector<AnchorNode> nodes_;
  std::vector<std::int8_t> reel_sight_;            // per voxel: -1 unknown, 0 hidden, 1 seen
  std::unordered_map<std::uint64_t, bool> sight_;  // (node, voxel) for the other anchors
  std::unordered_map<std::uint64_t, bool> relax_;  // (node, voxel): relaxes() answers
  // Anchors met twice (the same point over the same stack) share a node.
  struct AnchorKey {
    std::uint32_t below;
    std::int64_t x, y, z;  // the point in units of 0.1 mm
    bool operator==(const AnchorKey&) const = default;
  };
  struct AnchorKeyHash {
    std::size_t operator()(const AnchorKey& key) const;
  };
  std::unordered_map<AnchorKey, std::uint32_t, AnchorKeyHash> interned_;
};

}  // namespace tava::plan_detail
