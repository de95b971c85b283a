// The search label's tether: a persistent contact stack (a tree of anchors shared by every
// state) and the contact rule that moves a label one step. What the rule learns about an
// anchor node and a voxel (line of sight, the relax test, the step's outcome) is kept in one
// record per (node, voxel), found through an open-addressing hash table, so each is computed
// once however many states ask.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tava/plan/paged_array.hpp"
#include "tava/plan/risk_search.hpp"

namespace tava::plan_detail {

using AnchorNode = RiskField::AnchorNode;

class TetherLabels {
 public:
  // `expected_facts`: how many (node, voxel) records to make room for at the start.
  TetherLabels(const VoxelMap& map, const Vec3& reel, const RiskSearchConfig& config,
               std::size_t expected_facts = 0);

  // The table doubles as records come. A full field makes a few per voxel (about 6 on
  // indoor-mockup at 0.1 m); a search that stops early a few hundred in all, for which sizing
  // the table for the whole grid up front (64 MB) was most of its time.
  static constexpr std::size_t kFactsPerVoxel = 4;
  static constexpr std::size_t kInitialFacts = std::size_t{1} << 15U;

  // The label after stepping from voxel `from` (label `node`) to its neighbour `to`, or
  // nothing when the tether rule forbids the step (a forbidden or excess contact, a double
  // wrap within one step, or the tether too long). `tether` receives the tether at `to`.
  std::optional<std::uint32_t> step(std::uint32_t node, std::size_t from, std::size_t to,
                                    TetherState& tether);

  // step(node, from, to) with the traverse cost of the tether it leaves, remembered: `move`
  // is the move from `from` to `to`. The outcome depends on the label and the target voxel
  // only, except when the step wraps a contact (then on `from` too, hence the move).
  static constexpr std::uint32_t kRejected = 0xFFFFFFFEU;  // Outcome::node: step forbidden
  struct Outcome {
    std::uint32_t node = kRejected;  // the label at `to`
    double traverse = 0.0;           // costs.traverse_cost of the tether there
  };
  const Outcome& cached_step(std::uint32_t node, std::size_t from, std::size_t to, int move,
                             const StepCostModel& costs);

  // Why a path cannot start at `voxel` with the reel's straight tether (the reel does not see
  // it, so the tether's contacts there are not known; or that tether is too long or breaks the
  // planner's clearance), or nothing when it can.
  std::optional<std::string> start_problem(std::size_t voxel) const;

  // The tether at voxel `voxel` with label `node`.
  TetherState tether_at(std::uint32_t node, std::size_t voxel) const;

  const std::vector<AnchorNode>& nodes() const { return nodes_; }
  std::vector<AnchorNode> release_nodes() { return std::move(nodes_); }

 private:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFU;
  static constexpr std::uint32_t kUncomputed = 0xFFFFFFFFU;  // Outcome::node: not known yet
  static constexpr std::uint32_t kWraps = 0xFFFFFFFDU;       // Outcome::node: see wrap_block
  // What is known about one anchor node and one voxel.
  struct Fact {
    std::uint32_t node = 0;
    std::int8_t sight = -1;             // the node's anchor sees the voxel: -1 unknown, 0, 1
    std::int8_t relax = -1;             // relaxes(node, voxel): -1 unknown, 0, 1
    std::uint32_t relaxed = 0;          // when the step wraps: the node it wraps from
    std::uint32_t wrap_block = kNone;   // when it wraps: outcomes per move in wrap_outcomes_
    Outcome outcome{kUncomputed, 0.0};  // of stepping into the voxel with this node
  };

  Vec3 center(std::size_t voxel) const;
  // The index of the fact for (node, voxel), added when missing.
  std::uint32_t fact(std::uint32_t node, std::size_t voxel);
  void grow_table();
  static std::size_t slot_of(std::uint64_t key, std::size_t mask);
  // The hash table starts at twice the facts expected (so at most half full), clamped.
  static constexpr std::size_t kMinTableSize = std::size_t{1} << 10U;
  static constexpr std::size_t kMaxInitialTableSize = std::size_t{1} << 22U;
  static constexpr std::uint64_t kHashMultiplier = 0x9E3779B97F4A7C15ULL;  // Fibonacci hashing
  bool sees(std::uint32_t node, std::size_t voxel);
  // Whether the anchor below `node` sees `voxel` with nothing wrapped in between.
  bool relaxes(std::uint32_t node, std::size_t voxel);
  // The node after popping every contact that relaxes at `voxel`.
  std::uint32_t relax_all(std::uint32_t node, std::size_t voxel);
  // Wraps from `node` (which does not see `to`): the new node, or nothing when forbidden.
  std::optional<std::uint32_t> wrap(std::uint32_t node, std::size_t from, std::size_t to);
  // Whether the tether ending at `voxel` with `node` is within its length and clearance.
  bool tether_allowed(std::uint32_t node, std::size_t voxel, const TetherState& tether) const;
  // The outcome of ending a step at `voxel` with `node` (tether_allowed, then the cost).
  Outcome finish(std::uint32_t node, std::size_t voxel, const StepCostModel& costs) const;
  std::uint32_t intern(const Vec3& point, ObjectId object, std::uint32_t below);

  const VoxelMap& map_;
  RiskSearchConfig config_;
  double triangle_margin_;
  std::vector<AnchorNode> nodes_;
  // Open addressing with linear probing: (node << 32 | voxel) -> index into facts_.
  struct Slot {
    std::uint64_t key = kEmptyKey;
    std::uint32_t fact = 0;
  };
  static constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};
  std::vector<Slot> table_;  // a power of two long, at most half full
  std::vector<Fact> facts_;
  // Per voxel, the last step outcome that did not wrap, and the label it was for. Most steps
  // into a voxel come from its neighbours' expansions with the same label (the reel's, over
  // most of a room): this array answers them without the large table and its records.
  struct RecentStep {
    std::uint32_t node = kNone;
    Outcome outcome;
  };
  static constexpr std::size_t kRecentPage = 4096;
  PagedArray<RecentStep, kRecentPage> recent_;
  std::vector<Outcome> wrap_outcomes_;  // kMoveCount per block
  // Anchors met twice (the same point over the same stack; contacts lie on a 0.1 mm lattice,
  // find_grazing_contact) share a node.
  std::map<std::array<std::int64_t, 4>, std::uint32_t> interned_;
};

}  // namespace tava::plan_detail
