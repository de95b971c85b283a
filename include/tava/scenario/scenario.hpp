// A scenario: the map, the robots and the tasks of one deployment (docs/architecture.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tava/core/frames.hpp"
#include "tava/core/rate_limits.hpp"
#include "tava/map/primitives.hpp"
#include "tava/map/visibility_field.hpp"
#include "tava/map/voxel_map.hpp"
#include "tava/risk/risk_model.hpp"

namespace tava {

// A map source that is a file: an OctoMap or a point cloud, placed by a translation.
struct MapFileSource {
  std::string path;            // as written in the scenario (relative to its folder)
  std::string resolved_path;   // the path to open
  std::string format;          // "bt", "ot", "pcd" or "ply" (from the extension)
  Vec3 offset = Vec3::Zero();  // added to every point of the file, metres
  int line = 0;                // where the file is named, for error messages
};

// One named object of the map: a primitive or a file.
struct ObjectSpec {
  MapObject object;                    // name, colour, tether contact flag
  std::optional<Primitive> primitive;  // exactly one of primitive and file is set
  std::optional<MapFileSource> file;
  int line = 0;  // where the object is defined, for error messages
};

struct MapSpec {
  Vec3 min_corner = Vec3::Zero();
  Vec3 max_corner = Vec3::Zero();
  double resolution = 0.1;  // voxel edge, metres
  std::vector<ObjectSpec> objects;
  VisibilityConfig visibility;  // how the visibility field is computed on this map
};

struct UgvSpec {
  PlanarPose start;                 // where the UGV stands, on the ground
  Vec3 reel_offset = Vec3::Zero();  // tether reel (centre of the landing platform), UGV frame
  int line = 0;                     // where the UGV is defined, for error messages
  Vec3 reel_position() const { return start.to_world(reel_offset); }
};

struct UavSpec {
  double radius = 0.5;                // flight tolerance: obstacles are inflated by this, metres
  double body_radius = 0.2;           // the airframe's bounding sphere: what collides in the
                                      // simulator, metres; at most `radius` (a smaller radius
                                      // without a body_radius makes them equal)
  double max_tether_length = 10.0;    // metres of tether on the reel
  double tether_margin = 0.2;         // a planned tether passes objects that forbid contact by
                                      // at least this, metres (tava/map/tether_margin.hpp)
  double wrap_margin = 0.3;           // a planned free tether wraps an edge or keeps the UAV
                                      // this far from wrapping it (the hover's excursion),
                                      // metres (tava/tether/wrap_margin.hpp)
  double approach_wrap_margin = 0.1;  // where no plan keeps wrap_margin (a wrap approached on
                                      // a fine grid), the planner's second try keeps this, m
  double edge_end_margin = 0.1;       // planned tether contacts lie on an edge this far from its
                                      // ends, not at corners, metres (tava/tether/contact_edge.hpp)
  bool level_edge_contacts = false;   // planned tether contacts may lie on level edges (a box's
                                      // top), where the follower misreads the tether
  double max_elevation_rate = 0.25;   // rad/s (Fotokite limit)
  double max_azimuth_rate = 0.2;      // rad/s
  double max_yaw_rate = 0.4;          // rad/s
  double max_gimbal_rate = 0.3;       // rad/s
  double max_reel_rate = 0.5;         // m/s of tether paid out or reeled in
  double hover_height = 1.0;          // take-off climbs this far above the reel, metres
  RateLimits rate_limits() const {
    return {max_reel_rate, max_elevation_rate, max_azimuth_rate, max_yaw_rate, max_gimbal_rate};
  }
};

struct TaskSpec {
  std::string name;           // e.g. "pass-gap"
  std::string affordance;     // reachability, passability, manipulability or traversability
  Vec3 point = Vec3::Zero();  // where the primary robot acts, world frame
  double heading = 0.0;       // direction it acts in, radians (task frame +x)
  int line = 0;
  TaskFrame frame() const { return TaskFrame(point, heading); }
};

// The viewpoint study whose manifolds value the views of this scenario's tasks.
struct ViewpointStudySpec {
  std::string viewpoints;  // viewpoints.csv, resolved against the scenario's folder
  std::string trials;      // trials.csv, likewise
  int line = 0;
};

struct Scenario {
  std::string name;
  std::string source;  // the file it was loaded from
  MapSpec map;
  UgvSpec ugv;
  UavSpec uav;
  std::vector<TaskSpec> tasks;
  std::optional<ViewpointStudySpec> viewpoint_study;  // none: viewpoints cannot be valued
  RiskConfig risk;  // the risk profile, elements and cap; default: config/risk-field.yaml

  // The task with this name, or nullptr.
  const TaskSpec* find_task(const std::string& task_name) const;
};

// Parses and validates a scenario file: unknown keys, wrong types, missing fields and
// out-of-range values are InputError with the file, line and key. Does not read map files.
Scenario load_scenario(const std::string& path);
// The same from text in memory; `source` names it in errors and anchors relative paths.
Scenario parse_scenario(const std::string& text, const std::string& source);

// Builds the voxel map: every object in order (later objects overwrite earlier ones), files
// read and placed. Then checks what needs the map: the UGV's reel and every task point must
// lie inside the map and outside obstacles. Throws InputError naming the file and line.
VoxelMap build_map(const Scenario& scenario);

}  // namespace tava
