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

json boolean() { return {{"type", "boolean"}}; }
json array_of(const json& items) { return {{"type", "array"}, {"items", items}}; }

// An enumeration: its values 0, 1, ... by name.
json enumeration(const std::string& title, std::initializer_list<const char*> names) {
  json values = json::array();
  int value = 0;
  for (const char* name : names) values.push_back({{"title", name}, {"const", value++}});
  return {{"title", title}, {"oneOf", values}};
}

json log_level() {
  return enumeration("foxglove.LogLevel",
                     {"UNKNOWN", "DEBUG", "INFO", "WARNING", "ERROR", "FATAL"});
}

json duration_field() {
  return {{"type", "object"},
          {"title", "duration"},
          {"properties",
           {{"sec", {{"type", "integer"}}},
            {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}}}};
}

json color() {
  return object("foxglove.Color",
                {{"r", number()}, {"g", number()}, {"b", number()}, {"a", number()}});
}

json point3() {
  return object("foxglove.Point3", {{"x", number()}, {"y", number()}, {"z", number()}});
}

json indices() { return array_of(unsigned_integer()); }

json scene_entity_schema() {
  // Each kind of primitive is a list of objects.
  const auto primitive = [](const char* title, const Fields& fields) {
    return array_of(object(title, fields));
  };
  return object(
      "foxglove.SceneEntity",
      {{"timestamp", time_field()},
       {"frame_id", string_field()},
       {"id", string_field()},
       {"lifetime", duration_field()},
       {"frame_locked", boolean()},
       {"metadata",
        primitive("foxglove.KeyValuePair", {{"key", string_field()}, {"value", string_field()}})},
       {"arrows", primitive("foxglove.ArrowPrimitive", {{"pose", pose()},
                                                        {"shaft_length", number()},
                                                        {"shaft_diameter", number()},
                                                        {"head_length", number()},
                                                        {"head_diameter", number()},
                                                        {"color", color()}})},
       {"cubes", primitive("foxglove.CubePrimitive",
                           {{"pose", pose()}, {"size", vector3()}, {"color", color()}})},
       {"spheres", primitive("foxglove.SpherePrimitive",
                             {{"pose", pose()}, {"size", vector3()}, {"color", color()}})},
       {"cylinders", primitive("foxglove.CylinderPrimitive", {{"pose", pose()},
                                                              {"size", vector3()},
                                                              {"bottom_scale", number()},
                                                              {"top_scale", number()},
                                                              {"color", color()}})},
       {"lines", primitive("foxglove.LinePrimitive",
                           {{"type", enumeration("foxglove.LineType",
                                                 {"LINE_STRIP", "LINE_LOOP", "LINE_LIST"})},
                            {"pose", pose()},
                            {"thickness", number()},
                            {"scale_invariant", boolean()},
                            {"points", array_of(point3())},
                            {"color", color()},
                            {"colors", array_of(color())},
                            {"indices", indices()}})},
       {"triangles", primitive("foxglove.TriangleListPrimitive", {{"pose", pose()},
                                                                  {"points", array_of(point3())},
                                                                  {"color", color()},
                                                                  {"colors", array_of(color())},
                                                                  {"indices", indices()}})},
       {"texts", primitive("foxglove.TextPrimitive", {{"pose", pose()},
                                                      {"billboard", boolean()},
                                                      {"font_size", number()},
                                                      {"scale_invariant", boolean()},
                                                      {"color", color()},
                                                      {"text", string_field()}})},
       {"models", primitive("foxglove.ModelPrimitive",
                            {{"pose", pose()},
                             {"scale", vector3()},
                             {"color", color()},
                             {"override_color", boolean()},
                             {"url", string_field()},
                             {"media_type", string_field()},
                             {"data", {{"type", "string"}, {"contentEncoding", "base64"}}}})}});
}

json xyz(const Vec3& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }

json xyzw(const Eigen::Quaterniond& q) {
  return {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}};
}

json rgba(const FoxgloveColor& c) { return {{"r", c.r}, {"g", c.g}, {"b", c.b}, {"a", c.a}}; }

json pose_json(const Vec3& position, const Eigen::Quaterniond& orientation) {
  return {{"position", xyz(position)}, {"orientation", xyzw(orientation)}};
}

json upright(const Vec3& position, double yaw = 0.0) {
  return pose_json(position, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ())));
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
    case FoxgloveType::kSceneUpdate:
      return "foxglove.SceneUpdate";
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
    case FoxgloveType::kSceneUpdate:
      return object(
          foxglove_name(type),
          {{"deletions", array_of(object("foxglove.SceneEntityDeletion",
                                         {{"timestamp", time_field()},
                                          {"type", enumeration("foxglove.SceneEntityDeletionType",
                                                               {"MATCHING_ID", "ALL"})},
                                          {"id", string_field()}}))},
           {"entities", array_of(scene_entity_schema())}},
          "Entities of a 3-D scene to add, replace or delete");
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
          {"pose", pose_json(position, orientation)}};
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

json cube_primitive(const Vec3& center, const Vec3& size, double yaw, const FoxgloveColor& color) {
  return {{"pose", upright(center, yaw)}, {"size", xyz(size)}, {"color", rgba(color)}};
}

json sphere_primitive(const Vec3& center, double diameter, const FoxgloveColor& color) {
  return {
      {"pose", upright(center)}, {"size", xyz(Vec3::Constant(diameter))}, {"color", rgba(color)}};
}

json cylinder_primitive(const Vec3& center, double diameter, double height,
                        const FoxgloveColor& color) {
  return {{"pose", upright(center)},
          {"size", xyz(Vec3(diameter, diameter, height))},
          {"bottom_scale", 1.0},
          {"top_scale", 1.0},
          {"color", rgba(color)}};
}

json line_strip(const std::vector<Vec3>& points, double thickness, const FoxgloveColor& color) {
  json xyz_points = json::array();
  for (const Vec3& point : points) xyz_points.push_back(xyz(point));
  return {{"type", 0},  // LINE_STRIP
          {"pose", upright(Vec3::Zero())},
          {"thickness", thickness},
          {"scale_invariant", false},
          {"points", xyz_points},
          {"color", rgba(color)},
          {"colors", json::array()},
          {"indices", json::array()}};
}

json scene_entity(double time, const std::string& id, const ScenePrimitives& primitives) {
  return {{"timestamp", foxglove_time(time)},
          {"frame_id", "world"},
          {"id", id},
          {"lifetime", {{"sec", 0}, {"nsec", 0}}},  // 0: until replaced or deleted
          {"frame_locked", false},
          {"metadata", json::array()},
          {"arrows", json::array()},
          {"cubes", primitives.cubes},
          {"spheres", primitives.spheres},
          {"cylinders", primitives.cylinders},
          {"lines", primitives.lines},
          {"triangles", json::array()},
          {"texts", json::array()},
          {"models", json::array()}};
}

json scene_update(const std::vector<json>& entities) {
  return {{"deletions", json::array()}, {"entities", entities}};
}

}  // namespace tava
