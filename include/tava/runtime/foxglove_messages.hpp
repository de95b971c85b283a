// Foxglove's message types that tava publishes, as JSON Schema and as JSON messages, so that
// Foxglove and Lichtblick draw tava's recordings (and, later, its live server) with their own
// panels. The schemas are written here from the types' field lists (docs.foxglove.dev, "Message
// schemas"); a test compares them, field by field, with npm @foxglove/schemas.
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tava/core/types.hpp"

namespace tava {

enum class FoxgloveType { kFrameTransform, kPoseInFrame, kLog, kSceneUpdate };

// "foxglove.FrameTransform" and so on: the schema's name in a channel.
std::string foxglove_name(FoxgloveType type);
// The type's JSON Schema: every field, its type and which are required, as Foxglove defines it.
nlohmann::json foxglove_schema(FoxgloveType type);

// Foxglove's log levels.
enum class FoxgloveLogLevel { kUnknown = 0, kDebug = 1, kInfo = 2, kWarning = 3, kError = 4 };

// Seconds on tava's clock as Foxglove's {sec, nsec}; negative times are clamped to 0.
nlohmann::json foxglove_time(double seconds);

// `child` in `parent`: a translation and a rotation (child to parent), at `time` seconds.
nlohmann::json frame_transform(double time, const std::string& parent, const std::string& child,
                               const Vec3& translation, const Eigen::Quaterniond& rotation);
// A pose in `frame` at `time` seconds.
nlohmann::json pose_in_frame(double time, const std::string& frame, const Vec3& position,
                             const Eigen::Quaterniond& orientation);
// A line of a log from `name` (e.g. "mission").
nlohmann::json log_line(double time, FoxgloveLogLevel level, const std::string& message,
                        const std::string& name);

// A colour, each channel in [0, 1].
struct FoxgloveColor {
  double r = 0.5;
  double g = 0.5;
  double b = 0.5;
  double a = 1.0;
};

// SceneUpdate's primitives, in `world` (the entity's frame).
nlohmann::json cube_primitive(const Vec3& center, const Vec3& size, double yaw,
                              const FoxgloveColor& color);
nlohmann::json sphere_primitive(const Vec3& center, double diameter, const FoxgloveColor& color);
// A vertical cylinder: its centre (half way up), diameter and height.
nlohmann::json cylinder_primitive(const Vec3& center, double diameter, double height,
                                  const FoxgloveColor& color);
nlohmann::json line_strip(const std::vector<Vec3>& points, double thickness,
                          const FoxgloveColor& color);

// The primitives of one entity, by kind.
struct ScenePrimitives {
  std::vector<nlohmann::json> cubes;
  std::vector<nlohmann::json> spheres;
  std::vector<nlohmann::json> cylinders;
  std::vector<nlohmann::json> lines;
};

// An entity in `world` that stays until replaced (an entity with the same id) or deleted.
nlohmann::json scene_entity(double time, const std::string& id, const ScenePrimitives& primitives);
// A SceneUpdate that adds or replaces `entities` and deletes none.
nlohmann::json scene_update(const std::vector<nlohmann::json>& entities);

}  // namespace tava
