// The viewpoint quality map: the study's ranked manifolds turned into a reward over the world
// around a task (docs/architecture.md, "The quality map").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tava/core/frames.hpp"
#include "tava/map/inflation.hpp"
#include "tava/map/scalar_field.hpp"
#include "tava/map/voxel_map.hpp"
#include "tava/viewpoint/study.hpp"

namespace tava {

// One study viewpoint as the planner sees it.
struct ViewpointReward {
  std::string id;
  Vec3 direction = Vec3::UnitX();  // unit vector from the task point, in the task frame
  int manifold_rank = 0;           // 1 = best
  double manifold_value = 0.0;     // the manifold's mean performance score (lower is better)
  double reward = 0.0;             // in [0, 1]: the best manifold 1, the worst 0
};

// One affordance's viewpoints with their rewards.
struct QualityModel {
  std::string affordance;
  double study_radius = 1.5;  // metres: the mean radius of the study's viewpoints
  std::vector<ViewpointReward> viewpoints;
};

// Rewards from one affordance's ranked manifolds: linear in manifold value, the best
// manifold's viewpoints 1 and the worst's 0 (all 1 when there is one manifold). Viewpoints the
// study never observed are left out. Throws std::invalid_argument when no viewpoint is left.
QualityModel make_quality_model(const ViewpointTable& table, const AffordanceManifolds& result);

struct QualityConfig {
  double min_distance_ratio = 0.6;    // no reward nearer the task than this x study radius
  double max_distance_ratio = 2.0;    // ... nor farther than this x study radius
  double min_elevation = 0.0;         // radians; below the hemisphere's base (the ground) none
  bool require_line_of_sight = true;  // a view that cannot see the task point is worth nothing
};

// A free voxel with a reward: where the UAV could look at the task from.
struct ViewpointCandidate {
  Index3 voxel = Index3::Zero();
  Vec3 position = Vec3::Zero();  // the voxel centre, world frame
  double reward = 0.0;
  std::string viewpoint_id;  // the nearest study viewpoint by angle
  int manifold_rank = 0;
  double distance_to_task = 0.0;  // metres
};

// Why voxels around the task got no reward, for reports.
struct QualityRejections {
  std::size_t outside_band = 0;      // nearer or farther than the radial band
  std::size_t below_ground = 0;      // below min_elevation
  std::size_t blocked = 0;           // inside an inflated obstacle
  std::size_t no_line_of_sight = 0;  // the task point is hidden from there
};

struct QualityMap {
  ScalarField reward;  // the reward of every voxel; 0 where none
  // Every voxel with a positive reward, best first: higher reward, then nearer the study
  // radius, then lower voxel index (deterministic).
  std::vector<ViewpointCandidate> candidates;
  QualityRejections rejections;
};

// The reward of each voxel centre p of the map: its direction from the task point, in the
// task frame, selects the nearest study viewpoint by angle, whose reward it takes, unless p is
// outside the radial band, below min_elevation, blocked in `inflated`, or (when required)
// without line of sight to the task point. Throws std::invalid_argument when `inflated` is not
// on the map's grid or the model has no viewpoint.
QualityMap compute_quality_map(const VoxelMap& map, const InflatedMask& inflated,
                               const TaskFrame& task, const QualityModel& model,
                               const QualityConfig& config = {});

}  // namespace tava
