#include "tava/runtime/foxglove_messages.hpp"

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <utility>
#include <vector>

namespace tava {
namespace {

using nlohmann::json;

// A field list in order; each field's schema.
using Fields = std::vector<std::pair<std::string, json>>;

json number() { return {{"type", "number"}}; }
json string_field() { return {{"type", "string"}}; }
json unsigned_integer() { return {{"type", "integer"}, {"minimum", 0}}; }

// An object type: its title, its fields, every field required (as Foxglove's are).
json object(const std::string& title, const Fields& fields, const std::string& description = "") {
  json properties = json::object();
  json required = json::array();
  for (const auto& [name, schema] : fields) {
    properties[name] = schema;
    required.push_back(name);
  }
  json schema = {{"title", title}, {"type", "object"}, {"properties", properties}};
  schema["required"] = required;
  if (!description.empty()) schema["description"] = description;
  return schema;
}

// Foxglove's time has no required list and a bounded nsec.
json time_field() {
  return {{"type", "object"},
          {"title", "time"},
          {"properties",
           {{"sec", unsigned_integer()},
            {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}}}};
}

json vector3() {
  return object("foxglove.Vector3", {{"x", number()}, {"y", number()}, {"z", number()}});
}

json quaternion() {
  return object("foxglove.Quaternion",
                {{"x", number()}, {"y", number()}, {"z", number()}, {"w", number()}});
}

json pose() {
  return object("foxglove.Pose", {{"position", vector3()}, {"orientation", quaternion()}});
}

json log_level() {
  json levels = json::array();
  const std::initializer_list<const char*> names = {"UNKNOWN", "DEBUG", "INFO",
                                                    "WARNING", "ERROR", "FATAL"};
  int value = 0;
  for (const char* name : names) levels.push_back({{"title", name}, {"const", value++}});
  return {{"title", "foxglove.LogLevel"}, {"oneOf", levels}};
}

json xyz(const Vec3& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }

json xyzw(const Eigen::Quaterniond& q) {
  return {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}};
}

}  // namespace

std::string foxglove_name(FoxgloveType type) {
  switch (type) {
    case FoxgloveType::kFrameTransform:
      return "foxglove.FrameTransform";
    case FoxgloveType::kPoseInFrame:
      return "foxglove.PoseInFrame";
    case FoxgloveType::kLog:
      return "foxglove.Log";
  }
  return "";
}

json foxglove_schema(FoxgloveType type) {
  switch (type) {
    case FoxgloveType::kFrameTransform:
      return object(foxglove_name(type),
                    {{"timestamp", time_field()},
                     {"parent_frame_id", string_field()},
                     {"child_frame_id", string_field()},
                     {"translation", vector3()},
                     {"rotation", quaternion()}},
                    "The pose of a child frame in its parent frame");
    case FoxgloveType::kPoseInFrame:
      return object(foxglove_name(type),
                    {{"timestamp", time_field()}, {"frame_id", string_field()}, {"pose", pose()}},
                    "A timestamped pose in a named frame");
    case FoxgloveType::kLog:
      return object(foxglove_name(type),
                    {{"timestamp", time_field()},
                     {"level", log_level()},
                     {"message", string_field()},
                     {"name", string_field()},
                     {"file", string_field()},
                     {"line", unsigned_integer()}},
                    "A log message");
  }
  return json::object();
}

json foxglove_time(double seconds) {
  if (!(seconds > 0.0)) return {{"sec", 0}, {"nsec", 0}};
  const double whole = std::floor(seconds);
  auto nsec = static_cast<std::int64_t>(std::llround((seconds - whole) * 1e9));
  auto sec = static_cast<std::int64_t>(whole);
  if (nsec >= 1000000000) {  // rounding up to the next second
    ++sec;
    nsec -= 1000000000;
  }
  return {{"sec", sec}, {"nsec", nsec}};
}

json frame_transform(double time, const std::string& parent, const std::string& child,
                     const Vec3& translation, const Eigen::Quaterniond& rotation) {
  return {{"timestamp", foxglove_time(time)},
          {"parent_frame_id", parent},
          {"child_frame_id", child},
          {"translation", xyz(translation)},
          {"rotation", xyzw(rotation)}};
}

json pose_in_frame(double time, const std::string& frame, const Vec3& position,
                   const Eigen::Quaterniond& orientation) {
  return {{"timestamp", foxglove_time(time)},
          {"frame_id", frame},
          {"pose", {{"position", xyz(position)}, {"orientation", xyzw(orientation)}}}};
}

json log_line(double time, FoxgloveLogLevel level, const std::string& message,
              const std::string& name) {
  return {{"timestamp", foxglove_time(time)},
          {"level", static_cast<int>(level)},
          {"message", message},
          {"name", name},
          {"file", ""},
          {"line", 0}};
}

}  // namespace tava
