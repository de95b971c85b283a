#include "tava/map/visibility_field.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "map/voxel_walk.hpp"
#include "tava/map/ray_cast.hpp"

namespace tava {

namespace {

// Rays traced side by side: one from each of kLanes neighbouring voxels of a z-row, all in
// the same direction. At any step their voxels are neighbours in memory as well, so one step
// of all of them is a contiguous load and a few vector operations, with no branch per ray.
constexpr int kLanes = 32;
using Lanes = std::array<std::uint16_t, kLanes>;  // a step index per lane (0 = none yet)
// Steps count in 16 bits: enough while no ray can take more steps on the grid, and a ray
// crosses each grid plane at most once, so it takes at most nx + ny + nz + 1.
constexpr std::size_t kMaxLaneSteps = 65535;
// Eight lanes in one 128-bit register (SSE2, NEON), through the GCC and Clang vector
// extension: GCC does not vectorise the lane loops by itself.
using LaneVector = std::uint16_t __attribute__((vector_size(16)));
constexpr int kVectorLanes = 8;
constexpr int kVectors = kLanes / kVectorLanes;
constexpr std::uint16_t kObstacle = 0xFFFF;  // an obstacle in the lanes' occupancy mask
// Below this many voxels, starting threads costs more than it saves.
constexpr std::size_t kParallelFrom = 1024;

// The voxels a ray from a voxel centre crosses in one direction, as offsets from the voxel it
// starts in. Every centre sits at the same place in its cube, so one template serves every
// start voxel and replaces cast_ray's set-up, clipping and bounds tests per ray.
struct RayTemplate {
  std::vector<std::ptrdiff_t> offset;  // flat index of each step, relative to the start voxel
  std::vector<float> entry;            // where the ray enters each step, voxels from the centre
  // [axis][c]: the first step off the grid for a ray that starts at coordinate c along the
  // axis (the template's length when there is none).
  std::array<std::vector<std::uint16_t>, 3> exit_step;
  // [s]: metres of free ray when step s is the first obstacle; [0] (never an obstacle, being
  // the start voxel) holds the full range, for rays that meet none.
  std::vector<double> free_length;
};

// The template of a unit direction on a grid of `dims`, as far as `max_range` or until no ray
// from inside the grid could still be on it.
RayTemplate make_template(const Vec3& direction, double resolution, double max_range,
                          const std::array<int, 3>& dims,
                          const std::array<std::ptrdiff_t, 3>& strides) {
  const double t_limit = max_range / resolution;
  const std::size_t max_steps = static_cast<std::size_t>(dims[0]) + dims[1] + dims[2] + 1;
  RayTemplate ray;
  const std::array<double, 3> d = {direction.x(), direction.y(), direction.z()};
  detail::VoxelWalk walk = detail::start_walk({0.5, 0.5, 0.5}, detail::inverse_direction(d),
                                              {0, 0, 0}, 0.0, strides, nullptr);
  // Per axis: the first step that lies m voxels from the start along the axis.
  std::array<std::vector<std::uint16_t>, 3> first_step_at;
  do {
    const auto step = static_cast<std::uint16_t>(ray.offset.size());
    ray.offset.push_back(walk.flat);
    ray.entry.push_back(static_cast<float>(walk.t));
    for (int axis = 0; axis < 3; ++axis) {
      if (static_cast<std::size_t>(std::abs(walk.voxel[axis])) == first_step_at[axis].size()) {
        first_step_at[axis].push_back(step);
      }
    }
    walk.advance();
  } while (walk.t <= t_limit && ray.offset.size() < max_steps);

  const auto length = static_cast<std::uint16_t>(ray.offset.size());
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<std::uint16_t>& exits = ray.exit_step[axis];
    // Along z, lanes past the end of a row read kLanes more entries: 0, nothing to trace.
    exits.assign(static_cast<std::size_t>(dims[axis]), length);
    if (axis == 2) {
      exits.resize(exits.size() + kLanes, 0);
    }
    if (walk.step[axis] == 0) {
      continue;
    }
    for (int c = 0; c < dims[axis]; ++c) {
      const auto to_edge = static_cast<std::size_t>(walk.step[axis] > 0 ? dims[axis] - c : c + 1);
      if (to_edge < first_step_at[axis].size()) {
        exits[static_cast<std::size_t>(c)] = first_step_at[axis][to_edge];
      }
    }
  }

  ray.free_length.resize(ray.entry.size());
  ray.free_length[0] = max_range;
  for (std::size_t s = 1; s < ray.entry.size(); ++s) {
    ray.free_length[s] = ray.entry[s] * resolution;
  }
  return ray;
}

// Traces the lanes' rays from the kLanes voxels at `voxels` (a padded occupancy mask); lane l
// stops at step limit[l], where it leaves the grid. Returns each lane's first obstacle step,
// 0 for none; a step at or past the lane's limit is no obstacle but a read beyond the grid's
// edge, to be ignored.
Lanes trace_lanes(const RayTemplate& ray, const std::uint16_t* voxels, const Lanes& limit) {
  const int end = *std::max_element(limit.begin(), limit.end());
  std::array<LaneVector, kVectors> limits{};
  std::memcpy(limits.data(), limit.data(), sizeof limits);
  std::array<LaneVector, kVectors> hits{};
  std::array<LaneVector, kVectors> met{};   // all ones in the lanes that met an obstacle
  for (int step = 1; step < end; ++step) {  // step 0 is the start voxel, which is free
    const std::uint16_t* here = voxels + ray.offset[static_cast<std::size_t>(step)];
    const auto step_index = static_cast<std::uint16_t>(step);
    for (int v = 0; v < kVectors; ++v) {
      LaneVector obstacle;
      std::memcpy(&obstacle, here + v * kVectorLanes, sizeof obstacle);
      // Record the step in the lanes that meet their first obstacle here.
      hits[v] |= obstacle & ~met[v] & step_index;
      met[v] |= obstacle;
    }
    if ((step & 7) == 7) {  // now and then: has every lane met an obstacle or left?
      const auto next = static_cast<std::uint16_t>(step + 1);
      LaneVector done = ~LaneVector{};
      for (int v = 0; v < kVectors; ++v) {
        done &= met[v] | reinterpret_cast<LaneVector>(limits[v] <= next);
      }
      std::array<std::uint64_t, 2> words{};
      std::memcpy(words.data(), &done, sizeof words);
      if ((words[0] & words[1]) == ~std::uint64_t{0}) {
        break;
      }
    }
  }
  Lanes hit;
  std::memcpy(hit.data(), hits.data(), sizeof hit);
  return hit;
}

void check_config(const VisibilityConfig& config) {
  if (config.ray_count < 1) {
    throw std::invalid_argument("visibility: ray_count must be at least 1");
  }
  if (!(config.max_range >= 0.0) || !std::isfinite(config.max_range)) {
    throw std::invalid_argument("visibility: max_range must be a finite number of metres >= 0");
  }
  if (config.threads < 0) {
    throw std::invalid_argument("visibility: threads must be 0 (OpenMP's default) or more");
  }
}

// One cast_ray per voxel and direction: for grids too long for the lanes' 16-bit steps.
void ray_by_ray(const VoxelMap& map, const VisibilityConfig& config, int threads,
                std::vector<float>& values) {
  const GridGeometry& grid = map.geometry();
  const std::vector<Vec3> directions = sphere_directions(config.ray_count);
  const auto count = static_cast<std::ptrdiff_t>(values.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
  for (std::ptrdiff_t index = 0; index < count; ++index) {
    if (map.occupied(static_cast<std::size_t>(index))) {
      continue;
    }
    const Vec3 centre = grid.center(grid.voxel_of_index(static_cast<std::size_t>(index)));
    double sum = 0.0;
    for (const Vec3& direction : directions) {
      const RayHit hit = cast_ray(map, centre, direction, config.max_range);
      sum += hit.hit ? hit.distance : config.max_range;
    }
    values[static_cast<std::size_t>(index)] =
        static_cast<float>(sum / static_cast<double>(directions.size()));
  }
}

}  // namespace

std::vector<Vec3> sphere_directions(int count) {
  if (count < 1) {
    throw std::invalid_argument("sphere_directions: count must be at least 1");
  }
  // Equal-area bands in z, each turned by the golden angle from the last.
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> directions;
  directions.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double radius = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double azimuth = golden_angle * i;
    directions.emplace_back(radius * std::cos(azimuth), radius * std::sin(azimuth), z);
  }
  return directions;
}

ScalarField compute_visibility_field(const VoxelMap& map, const VisibilityConfig& config) {
  check_config(config);
  const GridGeometry& grid = map.geometry();
  ScalarField field;
  field.geometry = grid;
  field.values.assign(grid.voxel_count(), 0.0f);
  if (field.values.empty()) {
    return field;
  }
  const int threads = config.threads == 0 ? omp_get_max_threads() : config.threads;
  const std::array<int, 3> dims = {grid.dims.x(), grid.dims.y(), grid.dims.z()};
  if (static_cast<std::size_t>(dims[0]) + dims[1] + dims[2] + 1 > kMaxLaneSteps) {
    ray_by_ray(map, config, threads, field.values);
    return field;
  }
  const std::array<std::ptrdiff_t, 3> strides = {static_cast<std::ptrdiff_t>(dims[1]) * dims[2],
                                                 dims[2], 1};
  std::vector<RayTemplate> rays;
  for (const Vec3& direction : sphere_directions(config.ray_count)) {
    rays.push_back(make_template(direction, grid.resolution, config.max_range, dims, strides));
  }

  // The obstacle mask with kLanes free voxels before and after, so that the lanes past either
  // end of the grid may read without a bounds test.
  std::vector<std::uint16_t> padded(field.values.size() + 2 * kLanes, 0);
  std::transform(map.voxels().begin(), map.voxels().end(), padded.begin() + kLanes,
                 [](ObjectId id) { return id != kFreeSpace ? kObstacle : std::uint16_t{0}; });
  const std::uint16_t* occupied = padded.data() + kLanes;

  const double ray_count = static_cast<double>(config.ray_count);
  const int rows = dims[0] * dims[1];
#pragma omp parallel for num_threads(threads) \
    schedule(dynamic) if (field.values.size() >= kParallelFrom)
  for (int row = 0; row < rows; ++row) {
    const int i = row / dims[1];
    const int j = row % dims[1];
    for (int k0 = 0; k0 < dims[2]; k0 += kLanes) {
      const std::ptrdiff_t first = static_cast<std::ptrdiff_t>(row) * dims[2] + k0;
      const int lanes = std::min(kLanes, dims[2] - k0);
      // Only free voxels trace rays.
      Lanes traced{};  // all ones where the lane traces
      for (int lane = 0; lane < lanes; ++lane) {
        traced[lane] = static_cast<std::uint16_t>(~occupied[first + lane]);
      }
      if (std::none_of(traced.begin(), traced.end(), [](std::uint16_t t) { return t != 0; })) {
        continue;
      }
      std::array<double, kLanes> sum{};
      for (const RayTemplate& ray : rays) {
        const std::uint16_t leave_xy = std::min(ray.exit_step[0][static_cast<std::size_t>(i)],
                                                ray.exit_step[1][static_cast<std::size_t>(j)]);
        const std::uint16_t* leave_z = ray.exit_step[2].data() + k0;
        Lanes limit;
        for (int lane = 0; lane < kLanes; ++lane) {
          limit[lane] = std::min(leave_xy, leave_z[lane]) & traced[lane];
        }
        const Lanes hit = trace_lanes(ray, occupied + first, limit);
        for (int lane = 0; lane < kLanes; ++lane) {
          // No obstacle before the lane leaves the grid: the full range, as outside is free.
          const bool met = hit[lane] != 0 && hit[lane] < limit[lane];
          sum[lane] += ray.free_length[met ? hit[lane] : 0];
        }
      }
      for (int lane = 0; lane < lanes; ++lane) {
        if (traced[lane] != 0) {
          field.values[static_cast<std::size_t>(first + lane)] =
              static_cast<float>(sum[lane] / ray_count);
        }
      }
    }
  }
  return field;
}

}  // namespace tava
