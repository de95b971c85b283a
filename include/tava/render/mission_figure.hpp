// The mission figure, like the paper's: obstacles, the inflated space, each leg's waypoints,
// contact points and tether, the chosen viewpoint and the task, in a top-down and a side view.
#pragma once

#include <string>
#include <vector>

#include "tava/core/types.hpp"
#include "tava/map/inflation.hpp"
#include "tava/map/voxel_map.hpp"

namespace tava {

// One flight to a viewpoint (or back to the platform). Plain data: the figure knows nothing of
// plans, simulators or scenario files.
struct MissionLeg {
  std::string label;               // e.g. "pass-gap", "return"; shown in the legend
  std::vector<Vec3> waypoints;     // the planned path, in order
  std::vector<Vec3> contacts;      // planned tether contact points (each drawn once)
  std::vector<Vec3> trajectory;    // where the UAV flew (ground truth), may be empty
  std::vector<Vec3> tether;        // the tether at the leg's end: reel, contacts, UAV
  bool has_viewpoint = false;      // false for a return leg
  Vec3 viewpoint = Vec3::Zero();   // where the camera looks from
  Vec3 task_point = Vec3::Zero();  // what it looks at
  std::string task_name;
};

struct MissionFigureInput {
  const VoxelMap* map = nullptr;           // required
  const InflatedMask* inflated = nullptr;  // optional: drawn as a light band around obstacles
  Vec3 reel = Vec3::Zero();
  std::vector<MissionLeg> legs;
  std::string title;
};

struct MissionFigureConfig {
  double panel_width_pixels = 720.0;    // width of the top panel; the side panel is at most this
  double side_view_height_ratio = 0.6;  // side panel height over top panel height, at most
  double trajectory_stride = 0.05;      // draw the trajectory every this many metres of travel
  double side_view_slab_margin = 1.0;   // metres beyond the mission's y-extent the side view shows
};

// An SVG with two panels: top-down (x right, y up) and side (x right, z up), stacked, with a
// legend on the right and a scale bar under each panel. Throws std::invalid_argument when
// input.map is null (also on a mask off the map's grid, a non-finite point or a bad config).
//
// Each panel is a group, <g class="top-view"> or <g class="side-view">, translated to its place
// on the page; inside it a world point lands at panel pixels
//   top view:  ((x - origin.x) * s, (max_y - y) * s),  s = panel_width_pixels / map x extent,
//   side view: ((x - origin.x) * t, (max_z - z) * t),  t = min(s, side_view_height_ratio *
//              top panel height / map z extent),
// where origin and max are the map grid's corners. The top view leaves out the floor: every
// object filling at least 90 % of the map's bottom layer.
//
// The side view shows a slab of the map, not all of it, so that a wall along the map's near
// side does not hide the mission: only the voxels (and inflated cells) whose centre's y lies
// within the legs' y-extent (their waypoints, contacts, trajectories, tethers, viewpoints and
// task points, and the reel) widened by side_view_slab_margin on each side and cut to the map.
// With no legs it shows the whole map. Its caption states the slab, e.g.
// "side view (x right, z up), y in [2.0, 4.1] m".
std::string render_mission_figure(const MissionFigureInput& input,
                                  const MissionFigureConfig& config = {});

}  // namespace tava
