#include "map/map_reference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>

#include "map/segment_sight.hpp"

namespace tava::reference {

std::vector<float> squared_distance_transform(const std::vector<std::uint8_t>& occupied,
                                              const Index3& dims) {
  const GridGeometry grid{Vec3::Zero(), 1.0, dims};
  if (occupied.size() != grid.voxel_count()) {
    throw std::invalid_argument("reference EDT: occupancy does not match dims");
  }
  std::vector<Index3> obstacles;
  for (std::size_t index = 0; index < occupied.size(); ++index) {
    if (occupied[index] != 0) {
      obstacles.push_back(grid.voxel_of_index(index));
    }
  }
  std::vector<float> squared(occupied.size(), std::numeric_limits<float>::infinity());
  for (std::size_t index = 0; index < occupied.size(); ++index) {
    const Index3 voxel = grid.voxel_of_index(index);
    for (const Index3& obstacle : obstacles) {
      const Index3 gap = voxel - obstacle;
      const std::int64_t distance = std::int64_t{gap.x()} * gap.x() +
                                    std::int64_t{gap.y()} * gap.y() +
                                    std::int64_t{gap.z()} * gap.z();
      squared[index] = std::min(squared[index], static_cast<float>(distance));
    }
  }
  return squared;
}

RayHit cast_ray(const VoxelMap& map, const Vec3& origin, const Vec3& direction, double max_range) {
  if (!origin.allFinite() || !direction.allFinite() || direction.isZero(0.0) ||
      !(max_range >= 0.0)) {
    throw std::invalid_argument("reference cast_ray: bad ray");
  }
  const GridGeometry& grid = map.geometry();
  // The unit direction and grid units, exactly as the fast caster computes them.
  const Vec3 unit = direction / direction.norm();
  Vec3 p;
  for (int axis = 0; axis < 3; ++axis) {
    p[axis] = (origin[axis] - grid.origin[axis]) / grid.resolution;
  }
  const double t_limit = max_range / grid.resolution;

  // The voxel holding a point (grid units): floor on every axis, except that the grid's max
  // faces belong to the last voxel (GridGeometry::voxel_containing). Nothing when off the grid.
  const auto voxel_at = [&](double t) -> std::optional<Index3> {
    Index3 voxel;
    for (int axis = 0; axis < 3; ++axis) {
      const double x = unit[axis] == 0.0 ? p[axis] : p[axis] + t * unit[axis];
      if (!(x >= 0.0 && x <= grid.dims[axis])) {
        return std::nullopt;
      }
      voxel[axis] = std::min(static_cast<int>(std::floor(x)), grid.dims[axis] - 1);
    }
    return voxel;
  };

  // Every plane crossing in (0, t_limit), plus both ends; past the last crossing the ray is
  // off the grid for good, so an infinite range may end one voxel later.
  std::vector<double> times = {0.0};
  for (int axis = 0; axis < 3; ++axis) {
    if (unit[axis] == 0.0) {
      continue;
    }
    for (int plane = 0; plane <= grid.dims[axis]; ++plane) {
      const double t = (plane - p[axis]) / unit[axis];
      if (t > 0.0 && t < t_limit) {
        times.push_back(t);
      }
    }
  }
  std::sort(times.begin(), times.end());
  times.push_back(std::isfinite(t_limit) ? t_limit : times.back() + 1.0);

  RayHit result;
  const auto occupied_at = [&](double t_sample, double t_entry) {
    const std::optional<Index3> voxel = voxel_at(t_sample);
    if (!voxel || !map.occupied(*voxel)) {
      return false;
    }
    result.hit = true;
    result.voxel = *voxel;
    result.distance = t_entry * grid.resolution;
    result.point = origin + unit * result.distance;
    result.object = map.object_at(*voxel);
    return true;
  };
  // The voxel the ray starts in, then the voxel of each stretch between two crossings, found
  // from the stretch's midpoint. Crossings at the same time leave no stretch between them: the
  // ray only touches the voxels there. A ray from outside thus enters the grid where it first
  // goes into a voxel, not where it merely touches the grid.
  if (occupied_at(0.0, 0.0)) {
    return result;
  }
  for (std::size_t n = 0; n + 1 < times.size(); ++n) {
    if (times[n + 1] > times[n] && occupied_at(0.5 * (times[n] + times[n + 1]), times[n])) {
      return result;
    }
  }
  return result;
}

LineOfSight line_of_sight(const VoxelMap& map, const Vec3& from, const Vec3& to) {
  return detail::segment_line_of_sight(map, from, to, &reference::cast_ray);
}

ScalarField visibility_field(const VoxelMap& map, const VisibilityConfig& config) {
  const GridGeometry& grid = map.geometry();
  const std::vector<Vec3> directions = sphere_directions(config.ray_count);
  ScalarField field;
  field.geometry = grid;
  field.values.assign(grid.voxel_count(), 0.0f);
  for (std::size_t index = 0; index < field.values.size(); ++index) {
    if (map.occupied(index)) {
      continue;
    }
    const Vec3 centre = grid.center(grid.voxel_of_index(index));
    double sum = 0.0;
    for (const Vec3& direction : directions) {
      const RayHit hit = tava::cast_ray(map, centre, direction, config.max_range);
      sum += hit.hit ? hit.distance : config.max_range;
    }
    field.values[index] = static_cast<float>(sum / static_cast<double>(directions.size()));
  }
  return field;
}

}  // namespace tava::reference
