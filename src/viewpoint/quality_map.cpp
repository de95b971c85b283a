#include "tava/viewpoint/quality_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tava/core/tether_coordinates.hpp"
#include "tava/map/ray_cast.hpp"

namespace tava {
namespace {

// The viewpoint whose direction makes the smallest angle with `direction` (both unit).
const ViewpointReward& nearest_by_angle(const QualityModel& model, const Vec3& direction) {
  const ViewpointReward* best = &model.viewpoints.front();
  double best_cosine = -std::numeric_limits<double>::infinity();
  for (const ViewpointReward& viewpoint : model.viewpoints) {
    const double cosine = viewpoint.direction.dot(direction);
    if (cosine > best_cosine) {
      best_cosine = cosine;
      best = &viewpoint;
    }
  }
  return *best;
}

}  // namespace

QualityModel make_quality_model(const ViewpointTable& table, const AffordanceManifolds& result) {
  const std::vector<Manifold>& manifolds = result.clustering.manifolds;
  if (result.viewpoints.empty() || manifolds.empty()) {
    throw std::invalid_argument("make_quality_model: '" + result.affordance +
                                "' has no clustered viewpoint");
  }
  const double best = manifolds.front().value;
  const double worst = manifolds.back().value;
  QualityModel model;
  model.affordance = result.affordance;
  double radius_sum = 0.0;
  for (std::size_t leaf = 0; leaf < result.viewpoints.size(); ++leaf) {
    const Viewpoint& viewpoint = table.viewpoints.at(result.viewpoints[leaf]);
    const int rank = result.clustering.rank_of.at(leaf);
    const Manifold& manifold = manifolds.at(static_cast<std::size_t>(rank - 1));
    ViewpointReward reward;
    reward.id = viewpoint.id;
    reward.direction = to_cartesian({1.0, viewpoint.elevation, viewpoint.azimuth});
    reward.manifold_rank = rank;
    reward.manifold_value = manifold.value;
    reward.reward = worst > best ? (worst - manifold.value) / (worst - best) : 1.0;
    model.viewpoints.push_back(reward);
    radius_sum += viewpoint.radius;
  }
  model.study_radius = radius_sum / static_cast<double>(model.viewpoints.size());
  return model;
}

QualityMap compute_quality_map(const VoxelMap& map, const InflatedMask& inflated,
                               const TaskFrame& task, const QualityModel& model,
                               const QualityConfig& config) {
  const GridGeometry& grid = map.geometry();
  if (inflated.geometry.dims != grid.dims || inflated.blocked.size() != grid.voxel_count()) {
    throw std::invalid_argument("compute_quality_map: the inflated mask is not on the map's grid");
  }
  if (model.viewpoints.empty()) {
    throw std::invalid_argument("compute_quality_map: the quality model has no viewpoint");
  }
  QualityMap quality;
  quality.reward = {grid, std::vector<float>(grid.voxel_count(), 0.0f)};
  const double min_distance = config.min_distance_ratio * model.study_radius;
  const double max_distance = config.max_distance_ratio * model.study_radius;

  // Only voxels in the box around the radial band's outer sphere can get a reward.
  Index3 lo;
  Index3 hi;
  for (int axis = 0; axis < 3; ++axis) {
    const double low = (task.origin()[axis] - max_distance - grid.origin[axis]) / grid.resolution;
    const double high = (task.origin()[axis] + max_distance - grid.origin[axis]) / grid.resolution;
    lo[axis] =
        static_cast<int>(std::clamp(std::floor(low), 0.0, static_cast<double>(grid.dims[axis])));
    hi[axis] =
        static_cast<int>(std::clamp(std::ceil(high), 0.0, static_cast<double>(grid.dims[axis])));
  }
  for (int i = lo.x(); i < hi.x(); ++i) {
    for (int j = lo.y(); j < hi.y(); ++j) {
      for (int k = lo.z(); k < hi.z(); ++k) {
        const Index3 voxel(i, j, k);
        const Vec3 centre = grid.center(voxel);
        const Vec3 offset = task.to_task(centre);
        const double distance = offset.norm();
        if (distance < min_distance || distance > max_distance) {
          ++quality.rejections.outside_band;
          continue;
        }
        const Vec3 direction = offset / distance;
        if (std::asin(std::clamp(direction.z(), -1.0, 1.0)) < config.min_elevation) {
          ++quality.rejections.below_ground;
          continue;
        }
        const std::size_t index = grid.index(voxel);
        if (inflated.blocked[index] != 0) {
          ++quality.rejections.blocked;
          continue;
        }
        if (config.require_line_of_sight && !line_of_sight(map, centre, task.origin())) {
          ++quality.rejections.no_line_of_sight;
          continue;
        }
        const ViewpointReward& nearest = nearest_by_angle(model, direction);
        quality.reward.values[index] = static_cast<float>(nearest.reward);
        if (nearest.reward > 0.0) {
          quality.candidates.push_back(
              {voxel, centre, nearest.reward, nearest.id, nearest.manifold_rank, distance});
        }
      }
    }
  }
  std::sort(quality.candidates.begin(), quality.candidates.end(),
            [&](const ViewpointCandidate& a, const ViewpointCandidate& b) {
              if (a.reward != b.reward) return a.reward > b.reward;
              const double a_off = std::abs(a.distance_to_task - model.study_radius);
              const double b_off = std::abs(b.distance_to_task - model.study_radius);
              if (a_off != b_off) return a_off < b_off;
              return grid.index(a.voxel) < grid.index(b.voxel);
            });
  return quality;
}

}  // namespace tava
