// The geometry of a dense voxel grid: where it lies, how fine it is, and index arithmetic.
#pragma once

#include <cstddef>
#include <optional>

#include "tava/core/types.hpp"

namespace tava {

// Voxel (i, j, k) covers origin + [i, i+1) x [j, j+1) x [k, k+1) times the resolution. Its
// centre is origin + ((i, j, k) + 0.5) * resolution. Flat indices are C order over
// (x, y, z): index = (i * ny + j) * nz + k, the layout of the exported NPY fields.
struct GridGeometry {
  Vec3 origin = Vec3::Zero();    // minimum corner of the grid, metres
  double resolution = 0.1;       // voxel edge length, metres
  Index3 dims = Index3::Zero();  // voxel count along x, y, z

  std::size_t voxel_count() const {
    return static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y()) *
           static_cast<std::size_t>(dims.z());
  }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(i) * static_cast<std::size_t>(dims.y()) +
            static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(dims.z()) +
           static_cast<std::size_t>(k);
  }
  std::size_t index(const Index3& voxel) const { return index(voxel.x(), voxel.y(), voxel.z()); }
  Index3 voxel_of_index(std::size_t index) const;

  bool contains(const Index3& voxel) const {
    return voxel.x() >= 0 && voxel.y() >= 0 && voxel.z() >= 0 && voxel.x() < dims.x() &&
           voxel.y() < dims.y() && voxel.z() < dims.z();
  }
  Vec3 center(const Index3& voxel) const {
    return origin + (voxel.cast<double>() + Vec3::Constant(0.5)) * resolution;
  }
  Vec3 max_corner() const { return origin + dims.cast<double>() * resolution; }

  // True when the point lies in the grid's closed box.
  bool contains_point(const Vec3& point) const;
  // The voxel whose half-open cube holds the point (the max faces map to the last voxel),
  // or nothing when the point lies outside the grid.
  std::optional<Index3> voxel_containing(const Vec3& point) const;
};

// 512^3: a larger grid is almost certainly a units mistake, and would exhaust memory.
inline constexpr std::size_t kDefaultMaxVoxels = std::size_t{1} << 27;

// A grid that covers [min_corner, max_corner] with cubes of edge `resolution`; the extent is
// rounded up to whole voxels. Throws std::invalid_argument on an empty or inverted box, a
// non-positive resolution, or more than `max_voxels` voxels.
GridGeometry make_grid_geometry(const Vec3& min_corner, const Vec3& max_corner, double resolution,
                                std::size_t max_voxels = kDefaultMaxVoxels);

}  // namespace tava
