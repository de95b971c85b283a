#include "tava/map/tether_margin.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "tava/map/ray_cast.hpp"

namespace tava {

VoxelMap with_tether_margin(const VoxelMap& map, double margin, const std::vector<Vec3>& keep_free,
                            GrownObjects grown_objects) {
  if (!std::isfinite(margin) || margin < 0.0) {
    throw std::invalid_argument("with_tether_margin: the margin must be finite and >= 0");
  }
  VoxelMap grown = map;
  const GridGeometry& grid = map.geometry();
  if (margin == 0.0 || grid.voxel_count() == 0) {
    return grown;
  }
  std::vector<std::uint8_t> kept(grid.voxel_count(), 0);
  for (const Vec3& point : keep_free) {
    if (const std::optional<Index3> voxel = grid.voxel_containing(point)) {
      kept[grid.index(*voxel)] = 1;
    }
  }
  const double resolution = grid.resolution;
  // Two cubes k voxels apart along an axis are (|k| - 1) voxels apart there; a neighbour is
  // within the margin when the gaps' Euclidean length is below it.
  const int reach = static_cast<int>(std::ceil(margin / resolution));
  for (int i = 0; i < grid.dims.x(); ++i) {
    for (int j = 0; j < grid.dims.y(); ++j) {
      for (int k = 0; k < grid.dims.z(); ++k) {
        const ObjectId object = map.object_at(Index3(i, j, k));
        if (object == kFreeSpace || (grown_objects == GrownObjects::kForbiddingContact &&
                                     map.object(object).tether_contact_allowed)) {
          continue;
        }
        for (int di = -reach; di <= reach; ++di) {
          for (int dj = -reach; dj <= reach; ++dj) {
            for (int dk = -reach; dk <= reach; ++dk) {
              const Index3 neighbour(i + di, j + dj, k + dk);
              if (!grid.contains(neighbour) || grown.occupied(neighbour) ||
                  kept[grid.index(neighbour)] != 0) {
                continue;
              }
              double gap_squared = 0.0;
              for (const int offset : {di, dj, dk}) {
                const double gap = std::max(0, std::abs(offset) - 1) * resolution;
                gap_squared += gap * gap;
              }
              if (gap_squared < margin * margin) {
                grown.set(neighbour, object);
              }
            }
          }
        }
      }
    }
  }
  return grown;
}

TetherClearance::TetherClearance(const VoxelMap& map, double margin,
                                 const std::vector<Vec3>& keep_free)
    : grown_(with_tether_margin(map, margin, keep_free)), margin_(margin) {
  // Only what forbids contact stays: the real map's line of sight already keeps the tether out
  // of the objects that allow it.
  for (std::size_t index = 0; index < grown_.geometry().voxel_count(); ++index) {
    const ObjectId object = grown_.object_at(index);
    if (object != kFreeSpace && grown_.object(object).tether_contact_allowed) {
      grown_.set(index, kFreeSpace);
    }
  }
}

double TetherClearance::anchor_skip() const {
  return margin_ == 0.0 ? 0.0 : margin_ + std::sqrt(3.0) * grown_.geometry().resolution;
}

ObjectId TetherClearance::violated_by(const Vec3& anchor, const Vec3& end,
                                      bool end_is_anchor) const {
  if (margin_ == 0.0) return kFreeSpace;
  const Vec3 along = end - anchor;
  const double length = along.norm();
  const double skip = anchor_skip();
  if (!(length > (end_is_anchor ? 2.0 : 1.0) * skip)) return kFreeSpace;
  const Vec3 direction = along / length;
  const Vec3 to = end_is_anchor ? Vec3(end - skip * direction) : end;
  const LineOfSight sight = line_of_sight(grown_, anchor + skip * direction, to);
  return sight.clear ? kFreeSpace : sight.blocker.object;
}

}  // namespace tava
