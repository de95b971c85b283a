// Top-down pictures of a map, so a newcomer sees what was loaded.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tava/core/frames.hpp"
#include "tava/map/scalar_field.hpp"
#include "tava/map/voxel_map.hpp"

namespace tava {

struct TaskMarker {
  std::string name;
  Vec3 point = Vec3::Zero();
  double heading = 0.0;  // radians
};

// What to draw on top of the map. Plain data: the picture knows nothing of scenario files.
struct MapMarkers {
  std::optional<PlanarPose> ugv;  // drawn as an arrowhead at its pose
  std::optional<Vec3> reel;       // the tether's origin
  std::vector<TaskMarker> tasks;  // dot, heading arrow and name
};

struct MapPictureConfig {
  double width_pixels = 960.0;  // width of the map area; height follows the map's aspect
  std::string title;            // drawn above the map
};

// Objects in their colours, each column shaded by the height of its top voxel (lighter is
// higher), markers, a legend, a height key and a scale bar.
std::string render_map_top_down(const VoxelMap& map, const MapMarkers& markers,
                                const MapPictureConfig& config);

// One horizontal slice of a field at height `z` (metres), coloured by value with a colour bar;
// obstacles in the slice are drawn dark. Throws std::invalid_argument when z is off the map.
std::string render_field_slice(const VoxelMap& map, const ScalarField& field, double z,
                               const std::string& field_label, const MapMarkers& markers,
                               const MapPictureConfig& config);

// A perceptually ordered colour for t in [0, 1] (an approximation of viridis).
Rgb viridis(double t);

}  // namespace tava
