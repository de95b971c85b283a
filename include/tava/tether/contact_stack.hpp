// The tether's contact points, from the reel to the active one ([Xiao2018plan: the shifting-origin
// executor]).
#pragma once

#include <cstddef>
#include <vector>

#include "tava/core/tether_coordinates.hpp"
#include "tava/core/types.hpp"
#include "tava/map/voxel_map.hpp"

namespace tava {

// One anchor of the tether: the reel (entry 0) or a point where it wraps an obstacle edge.
struct ContactPoint {
  Vec3 point = Vec3::Zero();
  ObjectId object = kFreeSpace;  // the obstacle it wraps; kFreeSpace for the reel
  double segment_length = 0.0;   // straight length from the anchor below it, metres
  double static_length = 0.0;    // tether from the reel to this point along the stack
};

// A stack of anchors that is never empty: the reel stays at the bottom.
class ContactStack {
 public:
  explicit ContactStack(const Vec3& reel);

  const Vec3& reel() const { return entries_.front().point; }
  // The active anchor, the origin of the effective tether: the top contact, or the reel.
  const ContactPoint& active() const { return entries_.back(); }
  // The anchor below the active one, or nullptr when the reel is active.
  const ContactPoint* previous() const;
  std::size_t contact_count() const { return entries_.size() - 1; }
  // Reel first, active last.
  const std::vector<ContactPoint>& entries() const { return entries_; }
  // Tether length from the reel to the active anchor (L_sta).
  double static_length() const { return active().static_length; }

  void push(const Vec3& point, ObjectId object);
  // Removes the active contact; throws std::logic_error when only the reel is left.
  void pop();

 private:
  std::vector<ContactPoint> entries_;
};

// The tether for a UAV at some position, split at the active anchor.
struct TetherSplit {
  double static_length = 0.0;   // L_sta: reel to the active anchor
  TetherCoordinates effective;  // (L_eff, theta_eff, phi_eff) from the active anchor
  TetherCoordinates commanded;  // (L_eff + L_sta, theta_eff, phi_eff), what is commanded
};
TetherSplit split_tether(const ContactStack& stack, const Vec3& uav_position);

// The inverse: the UAV position for a total tether length and angles measured at the active
// anchor (the length below the anchor, L_sta, is subtracted first).
Vec3 position_from_tether(const ContactStack& stack, const TetherCoordinates& total);

}  // namespace tava
