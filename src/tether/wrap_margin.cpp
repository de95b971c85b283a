#include "tava/tether/wrap_margin.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "tava/core/point_text.hpp"
#include "tava/map/ray_cast.hpp"
#include "tava/map/tether_margin.hpp"
#include "tava/tether/wander_contact.hpp"

namespace tava {

WrapMargin::WrapMargin(const VoxelMap& map, double margin, double approach_margin,
                       const std::vector<Vec3>& keep_free)
    : map_(&map), margin_(margin), approach_margin_(approach_margin) {
  if (!std::isfinite(margin) || margin < 0.0 || !std::isfinite(approach_margin) ||
      approach_margin < 0.0) {
    throw std::invalid_argument("WrapMargin: the margins must be finite and >= 0");
  }
  if (approach_margin > margin) {
    throw std::invalid_argument("WrapMargin: the approach margin must not exceed the margin");
  }
  if (margin > 0.0) {
    grown_ = with_tether_margin(map, margin, keep_free, GrownObjects::kAll);
    anchor_skip_ = margin + std::sqrt(3.0) * map.geometry().resolution;
  }
}

WrapMargin WrapMargin::approaching() const {
  WrapMargin copy = *this;
  copy.approaching_ = true;
  return copy;
}

std::optional<WanderContact> WrapMargin::violated_within(const Vec3& anchor, const Vec3& end,
                                                         double reach) const {
  if (!(reach > 0.0) || map_ == nullptr) return std::nullopt;
  if (reach > margin_) {
    throw std::invalid_argument("WrapMargin::violated_within: the reach exceeds the margin");
  }
  const Vec3 along = end - anchor;
  const double length = along.norm();
  if (!(length > anchor_skip_)) return std::nullopt;  // all of it is the anchor's own
  if (line_of_sight(grown_, anchor + (anchor_skip_ / length) * along, end).clear) {
    return std::nullopt;
  }
  WanderContactConfig wander;
  wander.radius = reach;
  wander.min_anchor_distance = anchor_skip_;
  return wander_contact(*map_, anchor, end, wander);
}

std::string WrapMargin::describe(const WanderContact& edge) const {
  const std::string name =
      map_ != nullptr && edge.object != kFreeSpace && edge.object <= map_->object_count()
          ? map_->object(edge.object).name
          : std::string("an obstacle");
  return fmt::format(
      "the free tether would wrap '{}' at {} were the UAV to move {:.3f} m off its waypoint; a "
      "plan wraps an edge or keeps the UAV {} m from wrapping it (uav.{})",
      name, describe_point(edge.point), edge.wander_needed, applied(),
      approaching_ ? "approach_wrap_margin" : "wrap_margin");
}

}  // namespace tava
