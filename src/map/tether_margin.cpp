#include "tava/map/tether_margin.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <stdexcept>

namespace tava {

VoxelMap with_tether_margin(const VoxelMap& map, double margin,
                            const std::vector<Vec3>& keep_free) {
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
        if (object == kFreeSpace || map.object(object).tether_contact_allowed) {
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

}  // namespace tava
