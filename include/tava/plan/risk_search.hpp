// The minimum-risk field: Dijkstra over direction-augmented states ([Xiao2020risk: the planner,
// Algorithm 2]).
//
// A path's risk is risk(P) = 1 - prod_i prod_k (1 - r_k(s_0..s_i)); in logs, a sum of
// c = -log(1 - r) terms, which a Dijkstra search can minimize. Each voxel is split into 27
// components, one per incoming move (26) plus "started here", so an action-dependent element
// (action length, turn) sees the last two moves: the search is exact for locale- and action-
// dependent elements. Traverse-dependent elements (tether length, contact count, the
// singularity above the active anchor) travel in the search label: the tether's contact
// stack, updated step by step by the tether module's contact rule (push on lost line of
// sight, pop when the anchor below sees the state and the triangle is free), never by
// re-planning a back-tracked path. Line-of-sight answers from each anchor are cached.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "tava/map/inflation.hpp"
#include "tava/map/voxel_map.hpp"
#include "tava/plan/moves.hpp"
#include "tava/plan/paged_array.hpp"
#include "tava/tether/contact_planner.hpp"

namespace tava {

// What the traverse-dependent elements see at a state.
struct TetherState {
  double length = 0.0;            // static + effective, metres
  std::size_t contacts = 0;       // contacts on the stack
  double anchor_elevation = 0.0;  // elevation of the state above the active anchor, rad
};

// The planner's narrow view of a risk model: each term is -log(1 - r) summed over the
// elements of one category at one state (+infinity: the state may not be entered).
class StepCostModel {
 public:
  virtual ~StepCostModel() = default;
  // Locale elements at a voxel (flat C-order index).
  virtual double locale_cost(std::size_t voxel) const = 0;
  // Action elements of arriving by `move` after `previous_move` (kNoMove: the first step).
  virtual double action_cost(int previous_move, int move) const = 0;
  // Traverse elements of a state with this tether.
  virtual double traverse_cost(const TetherState& tether) const = 0;
};

struct RiskSearchConfig {
  bool traverse_aware = true;     // carry the tether label; false: a straight tether from the reel
  ContactPlannerConfig contacts;  // graze tolerance, offset, max contacts, max tether length
  // The risk cap: no step is taken whose path risk would exceed it (RiskField::capped_steps
  // counts those refused); 1: no cap. plan_task lowers it to the risk model's max_risk.
  double max_risk = 1.0;
  // Called once per voxel when its minimum cost, -log(1 - risk), is settled (the first of its
  // components is popped; none is cheaper). Returning false stops the search: it still
  // expands the components of that same cost, so ties resolve as in the full field, and then
  // the field reports only the voxels settled so far (the others unreachable). Empty: the
  // full field.
  std::function<bool(std::size_t voxel, double cost)> on_settled;
  // A single destination: the search is then A*, ordered by cost plus a lower bound of the
  // cost left (the cheapest action cost per metre, times the straight distance; consistent,
  // so every voxel it settles still has its minimum cost), and voxels settle in that order.
  // With on_settled stopping at the goal it settles far fewer voxels than the full field.
  // Empty: plain Dijkstra.
  std::optional<Index3> goal;
  // Set from another thread, it ends the search at the next voxel settled: the field then holds
  // the voxels settled so far, the others unreachable (a plan made from it is not the full
  // field's; plan_task's caller drops it). Null: never stopped.
  const std::atomic<bool>* stop = nullptr;
};

// A state on a path out of the field, with the tether it has there.
struct FieldState {
  Index3 voxel = Index3::Zero();
  Vec3 position = Vec3::Zero();  // the voxel's centre
  int incoming_move = kNoMove;
  double risk = 0.0;  // risk of the path from the start through this state
  TetherState tether;
  Vec3 anchor = Vec3::Zero();  // the active anchor of the tether here
};

// The length of a path through states' voxel centres, metres.
double path_length(const std::vector<FieldState>& path);

class RiskField {
 public:
  RiskField() = default;

  const GridGeometry& geometry() const { return geometry_; }
  // Minimum path risk over the voxel's components; nullopt when unreachable.
  std::optional<double> risk_at(const Index3& voxel) const;
  // The minimum-risk path from the start to `voxel` (start first); empty when unreachable.
  std::vector<FieldState> path_to(const Index3& voxel) const;
  const Index3& start() const { return start_; }
  std::size_t expanded_count() const { return expanded_; }
  std::size_t reached_voxel_count() const { return reached_; }
  std::size_t anchor_count() const { return anchors_.size(); }  // distinct contact stacks
  // Steps the search refused because their path risk would exceed max_risk, where they
  // would have improved their target: nonzero when the cap, not only the tether, bounds it.
  std::size_t capped_steps() const { return capped_; }

  // The search's label tree: an anchor and the anchor below it (a persistent contact stack).
  struct AnchorNode {
    Vec3 point = Vec3::Zero();
    ObjectId object = kFreeSpace;
    std::uint32_t below = 0;     // the node under this one; the reel is its own
    std::uint32_t contacts = 0;  // contacts on the stack up to this node
    double static_length = 0.0;  // reel to this anchor
  };

 private:
  friend class RiskSearch;
  GridGeometry geometry_;
  Index3 start_ = Index3::Zero();
  // Per component, in pages of 512 voxels' components (a voxel's never straddle two): an
  // early-stopped search writes a few pages, not the whole grid's.
  static constexpr std::size_t kPage = (kMoveCount + 1) * 512;
  PagedArray<double, kPage> cost_;           // -log(1 - risk); +inf unreached
  PagedArray<std::uint32_t, kPage> parent_;  // the parent component
  PagedArray<std::uint32_t, kPage> anchor_;  // its AnchorNode
  std::vector<AnchorNode> anchors_;
  std::size_t expanded_ = 0;
  std::size_t reached_ = 0;  // voxels settled (every reached voxel is, in the end)
  std::size_t capped_ = 0;
};

// Computes the min-risk field from `start` over the voxels `free` leaves open (the map
// inflated by the UAV's radius). Moves go between free voxels whose straight segment keeps
// the UAV's sphere clear (every voxel of the move's bounding box is free). `map` is the
// original map, for the tether. Throws InfeasibleError when the start is not free.
RiskField compute_risk_field(const VoxelMap& map, const InflatedMask& free, const Vec3& reel,
                             const Vec3& start, const StepCostModel& costs,
                             const RiskSearchConfig& config = {});

// The risk of a given path of states (voxel centres, consecutive ones neighbours) under the
// same model and tether rule: the formula evaluated directly, for tests and baselines.
// Returns the summed cost, -log(1 - risk), or +infinity when the tether rule rejects the path
// or a state may not be entered.
double path_cost(const VoxelMap& map, const Vec3& reel, const std::vector<Index3>& voxels,
                 const StepCostModel& costs, const RiskSearchConfig& config = {});

}  // namespace tava
