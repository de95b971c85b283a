// Foxglove's message types that tava publishes, as JSON Schema and as JSON messages, so that
// Foxglove and Lichtblick draw tava's recordings (and, later, its live server) with their own
// panels. The schemas are written here from the types' field lists (docs.foxglove.dev, "Message
// schemas"); a test compares them, field by field, with npm @foxglove/schemas.
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>

#include "tava/core/types.hpp"

namespace tava {

enum class FoxgloveType { kFrameTransform, kPoseInFrame, kLog };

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

}  // namespace tava
