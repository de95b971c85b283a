#include "tava/map/ray_cast.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

#include "map/segment_sight.hpp"
#include "map/voxel_walk.hpp"

namespace tava {

namespace {

void check_ray(const Vec3& origin, const Vec3& direction, double max_range) {
  if (!origin.allFinite()) {
    throw std::invalid_argument("cast_ray: the origin must be finite");
  }
  if (!direction.allFinite() || direction.isZero(0.0)) {
    throw std::invalid_argument("cast_ray: the direction must be finite and non-zero");
  }
  if (!(max_range >= 0.0)) {
    throw std::invalid_argument("cast_ray: max_range must be zero or more");
  }
}

// The voxel coordinate along one axis (of `size` voxels) that a ray at p + t * d goes into at
// t = t_enter: the one whose near face (in the direction of travel) it has reached by then and
// whose far face it has not. A ray entering exactly through an edge thus goes into the voxel
// beyond it. -1 or `size` when it goes past the grid; the search stays within those bounds
// even when rounding (of a far-away origin) makes every crossing look alike.
int voxel_entered(double p, double inverse, double t_enter, int size) {
  const auto crossing = [p, inverse](int plane) {
    return detail::crossing_time(plane, p, inverse);
  };
  const double guess =
      std::clamp(std::floor(p + t_enter / inverse), -1.0, static_cast<double>(size));
  int voxel = static_cast<int>(guess);
  if (inverse > 0.0) {
    while (voxel < size && crossing(voxel + 1) <= t_enter) {
      ++voxel;
    }
    while (voxel >= 0 && crossing(voxel) > t_enter) {
      --voxel;
    }
  } else {
    while (voxel >= 0 && crossing(voxel) <= t_enter) {
      --voxel;
    }
    while (voxel < size && crossing(voxel + 1) > t_enter) {
      ++voxel;
    }
  }
  return voxel;
}

}  // namespace

RayHit cast_ray(const VoxelMap& map, const Vec3& origin, const Vec3& direction, double max_range) {
  check_ray(origin, direction, max_range);
  const GridGeometry& grid = map.geometry();
  RayHit result;
  if (grid.voxel_count() == 0) {
    return result;
  }
  const Vec3 unit = direction / direction.norm();
  const std::array<int, 3> dims = {grid.dims.x(), grid.dims.y(), grid.dims.z()};
  std::array<double, 3> p{};  // the origin in grid units
  std::array<double, 3> d{};
  for (int axis = 0; axis < 3; ++axis) {
    p[axis] = (origin[axis] - grid.origin[axis]) / grid.resolution;
    d[axis] = unit[axis];
  }
  const double t_limit = max_range / grid.resolution;

  const std::array<double, 3> inverse = detail::inverse_direction(d);

  // A ray that starts on the grid starts in the voxel holding its origin, where the max faces
  // belong to the last voxel (as in GridGeometry::voxel_containing).
  std::array<int, 3> voxel{};
  double t_enter = 0.0;
  const bool on_grid = p[0] >= 0.0 && p[0] <= dims[0] && p[1] >= 0.0 && p[1] <= dims[1] &&
                       p[2] >= 0.0 && p[2] <= dims[2];
  if (on_grid) {
    for (int axis = 0; axis < 3; ++axis) {
      voxel[axis] = std::min(static_cast<int>(p[axis]), dims[axis] - 1);
    }
  } else {
    // One from outside: slab test against the grid's box [0, dims] for where it enters, then
    // the voxel it goes into there; it misses if it only touches the box.
    double t_exit = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3; ++axis) {
      if (inverse[axis] == 0.0) {
        if (p[axis] < 0.0 || p[axis] > dims[axis]) {
          return result;
        }
        continue;
      }
      const double t_low = detail::crossing_time(0.0, p[axis], inverse[axis]);
      const double t_high = detail::crossing_time(dims[axis], p[axis], inverse[axis]);
      t_enter = std::max(t_enter, std::min(t_low, t_high));
      t_exit = std::min(t_exit, std::max(t_low, t_high));
    }
    if (t_enter > t_exit || t_enter > t_limit) {
      return result;
    }
    for (int axis = 0; axis < 3; ++axis) {
      voxel[axis] = inverse[axis] == 0.0
                        ? std::min(static_cast<int>(p[axis]), dims[axis] - 1)
                        : voxel_entered(p[axis], inverse[axis], t_enter, dims[axis]);
      if (voxel[axis] < 0 || voxel[axis] >= dims[axis]) {
        return result;
      }
    }
  }
  const std::array<std::ptrdiff_t, 3> strides = {static_cast<std::ptrdiff_t>(dims[1]) * dims[2],
                                                 dims[2], 1};
  detail::VoxelWalk walk = detail::start_walk(p, inverse, voxel, t_enter, strides, &dims);

  const ObjectId* voxels = map.voxels().data();
  for (;;) {
    if (voxels[walk.flat] != kFreeSpace) {
      result.hit = true;
      result.voxel = Index3(walk.voxel[0], walk.voxel[1], walk.voxel[2]);
      result.distance = walk.t * grid.resolution;
      result.point = origin + unit * result.distance;
      result.object = voxels[walk.flat];
      return result;
    }
    if (!walk.advance() || walk.t > t_limit) {
      return result;
    }
  }
}

LineOfSight line_of_sight(const VoxelMap& map, const Vec3& from, const Vec3& to) {
  if (!from.allFinite() || !to.allFinite()) {
    throw std::invalid_argument("line_of_sight: the end points must be finite");
  }
  return detail::segment_line_of_sight(map, from, to, &cast_ray);
}

}  // namespace tava
