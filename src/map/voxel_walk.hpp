// Amanatides-Woo voxel traversal, shared by the ray caster and the visibility field.
// Private to the map module.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace tava::detail {

// The voxels a ray crosses, one at a time, in grid units (a voxel is a unit cube; voxel v
// covers [v, v + 1) on each axis). The ray is p + t * d with |d| = 1, so t is the distance
// travelled in voxels.
//
// When the ray reaches two or three faces at the same t it crosses them together: a ray
// through an edge or a corner does not visit the voxels it only touches there. The walk thus
// visits the voxel it starts in, then exactly the voxels the ray passes through for a
// positive length, which is also what sampling the ray and flooring each sample finds.
struct VoxelWalk {
  std::array<int, 3> voxel{};                 // the current voxel
  std::ptrdiff_t flat = 0;                    // its flat index
  double t = 0.0;                             // where the ray entered it
  std::array<double, 3> t_next{};             // where the ray crosses the next face, per axis
  std::array<double, 3> t_delta{};            // the t one whole voxel takes, per axis
  std::array<int, 3> step{};                  // -1, 0 or +1: the direction of travel per axis
  std::array<std::ptrdiff_t, 3> flat_step{};  // flat index change of one step per axis
  std::array<int, 3> end{};                   // the voxel coordinate that is off the grid

  // Moves into the next voxel; false when that voxel is off the grid (the walk is over then).
  bool advance() {
    t = std::min(t_next[0], std::min(t_next[1], t_next[2]));
    for (int axis = 0; axis < 3; ++axis) {
      if (t_next[axis] == t) {
        voxel[axis] += step[axis];
        flat += flat_step[axis];
        t_next[axis] += t_delta[axis];
        if (voxel[axis] == end[axis]) {
          return false;
        }
      }
    }
    return true;
  }
};

// 1 / d per axis, or 0 for an axis the ray does not move along (including components so small
// that their inverse overflows, which would otherwise turn 0 * inf into NaN).
inline std::array<double, 3> inverse_direction(const std::array<double, 3>& d) {
  std::array<double, 3> inverse{};
  for (int axis = 0; axis < 3; ++axis) {
    const double value = 1.0 / d[axis];
    inverse[axis] = std::isfinite(value) ? value : 0.0;
  }
  return inverse;
}

// When the ray p + t * d crosses the grid plane at `plane` on one axis. Every test of the
// ray against a plane uses this one formula, so that equal crossing times compare equal.
inline double crossing_time(double plane, double p, double inverse) {
  return (plane - p) * inverse;
}

// A walk along p + t * d (grid units, |d| = 1, `inverse` from inverse_direction) that stands
// in `voxel`, entered at `t_start`. `strides` are the flat index strides of the grid and
// `dims` its size; a walk that should never leave (a template without a grid) passes strides
// of 0 and no dims.
inline VoxelWalk start_walk(const std::array<double, 3>& p, const std::array<double, 3>& inverse,
                            const std::array<int, 3>& voxel, double t_start,
                            const std::array<std::ptrdiff_t, 3>& strides,
                            const std::array<int, 3>* dims) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  VoxelWalk walk;
  walk.voxel = voxel;
  walk.t = t_start;
  for (int axis = 0; axis < 3; ++axis) {
    walk.flat += strides[axis] * voxel[axis];
    if (inverse[axis] > 0.0) {
      walk.step[axis] = 1;
      walk.t_next[axis] = crossing_time(voxel[axis] + 1, p[axis], inverse[axis]);
      walk.t_delta[axis] = inverse[axis];
      walk.end[axis] = dims != nullptr ? (*dims)[axis] : std::numeric_limits<int>::max();
    } else if (inverse[axis] < 0.0) {
      walk.step[axis] = -1;
      walk.t_next[axis] = crossing_time(voxel[axis], p[axis], inverse[axis]);
      walk.t_delta[axis] = -inverse[axis];
      walk.end[axis] = dims != nullptr ? -1 : std::numeric_limits<int>::min();
    } else {
      // Never the nearest crossing, since some other component of a unit vector is non-zero.
      walk.step[axis] = 0;
      walk.t_next[axis] = kInfinity;
      walk.t_delta[axis] = kInfinity;
      walk.end[axis] = std::numeric_limits<int>::min();
    }
    walk.flat_step[axis] = strides[axis] * walk.step[axis];
  }
  return walk;
}

}  // namespace tava::detail
