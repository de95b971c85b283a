// The margin a planned free tether keeps from wrapping an edge the plan runs it past.
//
// Objects that allow contact are not grown by the tether margin (tava/map/tether_margin.hpp):
// the tether may wrap them. But a free segment that passes one of their edges by a few
// centimetres is wrapped by the simulator's tether whenever the UAV lags or wanders that far,
// and not otherwise; the follower cannot always tell the two apart from the tether's angles,
// and the catenary read from the wrong anchor put the estimate 0.4–1.6 m off (indoor-mockup,
// over the column tops; docs/architecture.md, departure 19). So a planned free segment either wraps
// an edge or keeps the UAV `margin` from wrapping it. Every planned wrap is approached through
// states closer to the edge than one search step, so on a grid finer than the margin no wrap could
// be planned: where no plan keeps the margin, the task planner tries again with `approach_margin`
// (approaching(); `uav.approach_wrap_margin`, 0.1 m by default, 0 the plan as without the rule) and
// says which margin the plan keeps.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tava/map/voxel_map.hpp"
#include "tava/tether/contact_planner.hpp"
#include "tava/tether/path_follower.hpp"

namespace tava {

class WrapMargin {
 public:
  WrapMargin() = default;  // no margin: every free segment keeps it
  // `map` is the real map and must outlive this. `margin` and `approach_margin`: metres the
  // UAV may move square to its free segment before the segment wraps an edge (0: no rule); the
  // approach margin, the second try's, is at most the margin. `keep_free` as for with_tether_margin
  // (the reel). Throws std::invalid_argument on a negative or non-finite margin, or an approach
  // margin above the margin.
  WrapMargin(const VoxelMap& map, double margin, double approach_margin,
             const std::vector<Vec3>& keep_free = {});

  double margin() const { return margin_; }
  double approach_margin() const { return approach_margin_; }
  // What violated_by applies: the margin, or the approach margin for approaching()'s copy.
  double applied() const { return approaching_ ? approach_margin_ : margin_; }
  // This rule with the approach margin applied.
  WrapMargin approaching() const;

  // The edge that the free segment from `anchor` to the UAV at `end` wraps when the UAV moves
  // less than `reach` (at most the margin) square to it (wander_contact with `reach` as its
  // radius), or nothing when it does not. Edges within anchor_skip() of the anchor are the
  // anchor's own: the tether leaves its reel or a contact's edge there, wherever the objects
  // beside them stand (as TetherClearance skips them). A segment that is blocked already is
  // the contact rule's business and gives nothing here.
  std::optional<WanderContact> violated_within(const Vec3& anchor, const Vec3& end,
                                               double reach) const;
  // violated_within the applied margin.
  std::optional<WanderContact> violated_by(const Vec3& anchor, const Vec3& end) const {
    return violated_within(anchor, end, applied());
  }
  // The margin plus a voxel's diagonal (the grown voxels reach that far from an object).
  double anchor_skip() const { return anchor_skip_; }
  // Why `edge` (from violated_by) breaks the applied margin, for an InfeasibleError.
  std::string describe(const WanderContact& edge) const;

 private:
  const VoxelMap* map_ = nullptr;
  // Every object grown by the margin: a segment clear of it passes every obstacle by more
  // than the margin, so no move of its far end within the margin can reach one (the exact
  // test runs only where this one is blocked).
  VoxelMap grown_;
  double margin_ = 0.0;
  double approach_margin_ = 0.0;
  double anchor_skip_ = 0.0;
  bool approaching_ = false;
};

}  // namespace tava
