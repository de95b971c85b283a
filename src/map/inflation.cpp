#include "tava/map/inflation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tava {
namespace {

// Distance from the centre of voxel 0 to the cube of the voxel at `offset`, in voxel units.
double centre_to_cube(const Index3& offset) {
  double squared = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double gap = std::max(std::abs(offset[axis]) - 0.5, 0.0);
    squared += gap * gap;
  }
  return std::sqrt(squared);
}

// Every offset whose voxel cube a sphere of `radius` voxels around the centre of voxel 0
// touches, nearest first, so a search for an occupied one usually stops early.
std::vector<Index3> offsets_within(double radius, const Index3& dims) {
  const int reach =
      static_cast<int>(std::min(std::ceil(radius + 0.5), static_cast<double>(dims.maxCoeff())));
  std::vector<Index3> offsets;
  for (int i = -reach; i <= reach; ++i) {
    for (int j = -reach; j <= reach; ++j) {
      for (int k = -reach; k <= reach; ++k) {
        if (centre_to_cube({i, j, k}) <= radius) offsets.emplace_back(i, j, k);
      }
    }
  }
  std::sort(offsets.begin(), offsets.end(),
            [](const Index3& a, const Index3& b) { return a.squaredNorm() < b.squaredNorm(); });
  return offsets;
}

}  // namespace

std::size_t InflatedMask::blocked_count() const {
  return static_cast<std::size_t>(std::count(blocked.begin(), blocked.end(), std::uint8_t{1}));
}

InflatedMask inflate_obstacles(const VoxelMap& map, const ScalarField& distance, double radius) {
  if (!(radius >= 0.0)) {
    throw std::invalid_argument("inflate_obstacles: the radius must be zero or more metres");
  }
  const GridGeometry& grid = map.geometry();
  if (distance.geometry.dims != grid.dims || distance.values.size() != grid.voxel_count()) {
    throw std::invalid_argument("inflate_obstacles: the distance field is not on the map's grid");
  }
  InflatedMask mask{grid, std::vector<std::uint8_t>(grid.voxel_count(), 0)};
  const double radius_voxels = radius / grid.resolution;
  // An obstacle voxel whose centre is d voxels away reaches between d - sqrt(3)/2 and d - 1/2
  // towards this voxel's centre, so the distance field decides outside that band. The margin
  // absorbs the float rounding of the field, always towards blocking.
  constexpr double kMargin = 1e-6;
  const double surely_blocked = radius_voxels + 0.5 + kMargin;
  const double surely_free = radius_voxels + std::sqrt(3.0) / 2.0 + kMargin;
  const double grid_diagonal = grid.dims.cast<double>().norm();
  if (radius_voxels > grid_diagonal) {
    // Any obstacle at all reaches every voxel; no need for offsets that big.
    const bool any = map.occupied_count() > 0;
    std::fill(mask.blocked.begin(), mask.blocked.end(), static_cast<std::uint8_t>(any));
    return mask;
  }
  const std::vector<Index3> offsets = offsets_within(radius_voxels + kMargin, grid.dims);
  for (std::size_t index = 0; index < mask.blocked.size(); ++index) {
    const double d = static_cast<double>(distance.values[index]) / grid.resolution;
    if (d <= surely_blocked) {
      mask.blocked[index] = 1;
    } else if (d <= surely_free) {
      const Index3 voxel = grid.voxel_of_index(index);
      mask.blocked[index] = static_cast<std::uint8_t>(std::any_of(
          offsets.begin(), offsets.end(),
          [&](const Index3& offset) { return map.occupied_or_outside_free(voxel + offset); }));
    }
  }
  return mask;
}

VoxelMap inflated_voxel_map(const InflatedMask& mask) {
  VoxelMap map(mask.geometry);
  const ObjectId blocked = map.add_object({"inflated obstacles", {0, 0, 0}, false});
  for (std::size_t index = 0; index < mask.blocked.size(); ++index) {
    if (mask.blocked[index] != 0) map.set(index, blocked);
  }
  return map;
}

}  // namespace tava
