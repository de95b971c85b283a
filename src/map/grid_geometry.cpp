#include "tava/map/grid_geometry.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tava {

Index3 GridGeometry::voxel_of_index(std::size_t index) const {
  const auto nz = static_cast<std::size_t>(dims.z());
  const auto ny = static_cast<std::size_t>(dims.y());
  const auto k = static_cast<int>(index % nz);
  const auto j = static_cast<int>((index / nz) % ny);
  const auto i = static_cast<int>(index / (nz * ny));
  return {i, j, k};
}

bool GridGeometry::contains_point(const Vec3& point) const {
  const Vec3 upper = max_corner();
  return (point.array() >= origin.array()).all() && (point.array() <= upper.array()).all();
}

std::optional<Index3> GridGeometry::voxel_containing(const Vec3& point) const {
  if (!point.allFinite() || !contains_point(point)) {
    return std::nullopt;
  }
  Index3 voxel;
  for (int axis = 0; axis < 3; ++axis) {
    const double cell = std::floor((point[axis] - origin[axis]) / resolution);
    voxel[axis] = std::min(static_cast<int>(cell), dims[axis] - 1);
  }
  return voxel;
}

GridGeometry make_grid_geometry(const Vec3& min_corner, const Vec3& max_corner, double resolution,
                                std::size_t max_voxels) {
  if (!min_corner.allFinite() || !max_corner.allFinite()) {
    throw std::invalid_argument("bounds must be finite");
  }
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("resolution must be a positive number of metres");
  }
  GridGeometry geometry;
  geometry.origin = min_corner;
  geometry.resolution = resolution;
  double total = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double extent = max_corner[axis] - min_corner[axis];
    if (!(extent > 0.0)) {
      throw std::invalid_argument("bounds: max must exceed min on every axis");
    }
    // The small tolerance keeps an extent that is a whole number of voxels from gaining one
    // more through rounding (3.0 / 0.1 = 30.000000000000004).
    const double cells = std::ceil(extent / resolution - 1e-9);
    total *= cells;
    if (total > static_cast<double>(max_voxels)) {
      throw std::invalid_argument("the grid would have more than " + std::to_string(max_voxels) +
                                  " voxels; use a coarser resolution or smaller bounds");
    }
    geometry.dims[axis] = static_cast<int>(cells);
  }
  return geometry;
}

}  // namespace tava
