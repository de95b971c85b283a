// The map a planned tether is checked against: objects that forbid tether contact, grown.
//
// A planned tether that passes such an object by a few centimetres is wrapped around it by the
// first gust: in the simulator, 0.17 m of hover wander at the UAV moved the tether 0.15 m at a
// column it grazed, and the tether wrapped the column the plan had only just cleared. Growing
// those objects by a margin makes the planner keep the tether that far from them; objects that
// allow contact are left as they are, since the tether wraps their real edges.
#pragma once

#include <vector>

#include "tava/map/voxel_map.hpp"

namespace tava {

// Which objects with_tether_margin grows.
enum class GrownObjects {
  kForbiddingContact,  // those whose tether_contact_allowed is false
  kAll,
};

// A copy of `map` in which every free voxel whose cube lies closer than `margin` metres to the
// cube of a voxel of an object that forbids tether contact (or of any object, with kAll)
// belongs to that object (the first such object in C order, when two are near). Occupied
// voxels keep their object, and so do the voxels containing `keep_free` (the reel: a tether
// must be able to leave it). Throws std::invalid_argument on a negative or non-finite margin;
// 0 returns the map unchanged.
VoxelMap with_tether_margin(const VoxelMap& map, double margin,
                            const std::vector<Vec3>& keep_free = {},
                            GrownObjects grown = GrownObjects::kForbiddingContact);

// The clearance a planned tether keeps: its straight segments may not come closer than the
// margin to an object that forbids contact. This only rejects: where the tether wraps and
// releases is decided on the real map (the taut tether that the simulator, `tava risk eval`
// and `tava tether contacts` model), so the margin can make a plan more conservative, never
// hold a contact that the real tether would let go.
class TetherClearance {
 public:
  TetherClearance() = default;  // no margin: every segment is clear
  // The map grown as with_tether_margin(map, margin, keep_free).
  TetherClearance(const VoxelMap& map, double margin, const std::vector<Vec3>& keep_free = {});

  double margin() const { return margin_; }

  // The object that forbids contact which the straight tether from `anchor` to `end` passes
  // within the margin of, or kFreeSpace when it keeps the margin. The first anchor_skip()
  // metres from the anchor are not checked: a tether leaves its reel or a contact's edge
  // there, wherever the objects beside them stand; with `end_is_anchor` (a segment between two
  // contacts) nor are the last. Obstacles the segment itself crosses are the contact rule's
  // business (line of sight on the real map), not this test's.
  ObjectId violated_by(const Vec3& anchor, const Vec3& end, bool end_is_anchor = false) const;
  // How far from an anchor the test starts: the margin plus a voxel's diagonal, since the
  // grown voxels reach up to that far from an object.
  double anchor_skip() const;

 private:
  VoxelMap grown_;
  double margin_ = 0.0;
};

}  // namespace tava
