#include "tava/runtime/live_channels.hpp"

#include <algorithm>

#include "tava/runtime/foxglove_messages.hpp"

namespace tava {
namespace {

using nlohmann::json;

json typed(const char* type, const char* description) {
  return {{"type", type}, {"description", description}};
}

// A point as [x, y, z], and its schema.
json point_schema() {
  return {{"type", "array"}, {"items", {{"type", "number"}}}, {"description", "x, y, z"}};
}
json point_json(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json telemetry_schema() {
  const json rate = typed("number", "m/s for the length, rad/s for the rest");
  return {{"title", "tava.Telemetry"},
          {"description", "One control tick: the newest sample, the command sent, the follower"},
          {"type", "object"},
          {"properties",
           {{"time_s", typed("number", "the mission's clock, seconds")},
            {"sample",
             {{"type", {"object", "null"}},
              {"description", "the newest telemetry sample; null when none came yet"},
              {"properties",
               {{"age_s", typed("number", "how old it was at the tick")},
                {"arc_length_m", typed("number", "tether paid out")},
                {"elevation_rad", typed("number", "tether elevation at the UAV")},
                {"azimuth_rad", typed("number", "tether azimuth at the UAV")},
                {"gimbal_pitch_rad", typed("number", "positive up")},
                {"flight_state", typed("string", "perched, flying, ...")}}}}},
            {"command",
             {{"type", "object"},
              {"description", "the rates sent this tick"},
              {"properties",
               {{"length_rate", rate},
                {"elevation_rate", rate},
                {"azimuth_rate", rate},
                {"yaw_rate", rate},
                {"gimbal_rate", rate}}}}},
            {"leg", {{"type", {"integer", "null"}}, {"description", "the leg flown; null: none"}}},
            {"waypoint", typed("integer", "the waypoint flown to")},
            {"holding", typed("boolean", "the follower holds (its inputs went bad)")},
            {"hold_reason", typed("string", "why it holds")},
            {"contacts", typed("integer", "contacts on the planned stack")},
            {"wrapped", typed("integer", "contacts the tether wraps by the reading")},
            {"lateness_s", typed("number", "how late the tick started")}}},
          {"required", {"time_s", "sample", "command", "leg", "holding"}}};
}

json command_schema() {
  return {{"title", "tava.CommandAnswer"},
          {"description", "An operator command and the mission's answer"},
          {"type", "object"},
          {"properties",
           {{"time_s", typed("number", "the mission's clock when it was given")},
            {"command", typed("string", "hold, go, return, land, emergency_stop, ...")},
            {"accepted", typed("boolean", "whether the mission took it")},
            {"reason", typed("string", "why not, or what it did")}}},
          {"required", {"time_s", "command", "accepted", "reason"}}};
}

json plan_schema() {
  return {{"title", "tava.PlanSummary"},
          {"description", "A plan the mission took"},
          {"type", "object"},
          {"properties",
           {{"time_s", typed("number", "the mission's clock when it took it")},
            {"task", typed("string", "the task it serves, or the return")},
            {"risk", typed("number", "the path's formal risk")},
            {"reward", typed("number", "the viewpoint's reward")},
            {"utility", typed("number", "reward / risk")},
            {"viewpoint", point_schema()},
            {"task_point", point_schema()},
            {"waypoints", typed("integer", "how many")},
            {"contacts", typed("integer", "tether contacts planned at the last waypoint")}}},
          {"required", {"time_s", "task", "risk", "reward", "utility", "viewpoint", "waypoints"}}};
}

json pareto_schema() {
  const json candidate = {{"type", "object"},
                          {"properties",
                           {{"position", point_schema()},
                            {"reward", typed("number", "the viewpoint's reward")},
                            {"risk", typed("number", "of its minimum-risk path")},
                            {"utility", typed("number", "reward / risk")},
                            {"path_length_m", typed("number", "of its path, m")}}}};
  return {{"title", "tava.ParetoFront"},
          {"description", "The candidates no other beats in both reward and risk, by risk"},
          {"type", "object"},
          {"properties",
           {{"time_s", typed("number", "the mission's clock when the plan was taken")},
            {"task", typed("string", "the task")},
            {"front", {{"type", "array"}, {"items", candidate}}}}},
          {"required", {"time_s", "task", "front"}}};
}

json candidate_json(const RouteCandidate& candidate) {
  return {{"position", point_json(candidate.position)},
          {"reward", candidate.reward},
          {"risk", candidate.risk},
          {"utility", candidate.utility},
          {"path_length_m", candidate.path_length}};
}

ChannelSpec foxglove_channel(const char* topic, FoxgloveType type) {
  return ChannelSpec{topic, foxglove_name(type), "jsonschema", foxglove_schema(type).dump(),
                     "json"};
}

}  // namespace

const std::vector<ChannelSpec>& live_channels() {
  static const std::vector<ChannelSpec> channels = {
      foxglove_channel("/tf", FoxgloveType::kFrameTransform),
      foxglove_channel("/uav/pose_estimate", FoxgloveType::kPoseInFrame),
      ChannelSpec{"/telemetry", "tava.Telemetry", "jsonschema", telemetry_schema().dump(), "json"},
      foxglove_channel("/log", FoxgloveType::kLog),
      ChannelSpec{"/mission/commands", "tava.CommandAnswer", "jsonschema", command_schema().dump(),
                  "json"},
      foxglove_channel("/uav/pose", FoxgloveType::kPoseInFrame),
      foxglove_channel("/tether", FoxgloveType::kSceneUpdate),
      foxglove_channel("/map/scene", FoxgloveType::kSceneUpdate),
      foxglove_channel("/plan", FoxgloveType::kSceneUpdate),
      ChannelSpec{"/plan/report", "tava.PlanSummary", "jsonschema", plan_schema().dump(), "json"},
      foxglove_channel("/candidates", FoxgloveType::kSceneUpdate),
      ChannelSpec{"/candidates/pareto", "tava.ParetoFront", "jsonschema", pareto_schema().dump(),
                  "json"},
  };
  return channels;
}

std::vector<ChannelMessage> messages_of(const ControlTick& tick) {
  std::vector<ChannelMessage> messages;
  json sample = nullptr;
  if (tick.telemetry) {
    const Telemetry& t = *tick.telemetry;
    sample = {{"age_s", tick.time - t.time},        {"arc_length_m", t.arc_length},
              {"elevation_rad", t.elevation},       {"azimuth_rad", t.azimuth},
              {"gimbal_pitch_rad", t.gimbal_pitch}, {"flight_state", to_string(t.state)}};
  }
  const VehicleCommand& c = tick.command;
  messages.emplace_back(LiveChannel::kTelemetry,
                        json{{"time_s", tick.time},
                             {"sample", sample},
                             {"command",
                              {{"length_rate", c.length_rate},
                               {"elevation_rate", c.elevation_rate},
                               {"azimuth_rate", c.azimuth_rate},
                               {"yaw_rate", c.yaw_rate},
                               {"gimbal_rate", c.gimbal_rate}}},
                             {"leg", tick.leg == kNoLeg ? json(nullptr) : json(tick.leg)},
                             {"waypoint", tick.status.waypoint},
                             {"holding", tick.status.holding},
                             {"hold_reason", tick.status.hold_reason},
                             {"contacts", tick.status.contact_count},
                             {"wrapped", tick.status.wrapped_count},
                             {"lateness_s", tick.lateness}});
  if (tick.leg != kNoLeg && tick.telemetry) {
    const Eigen::Quaterniond& attitude = tick.telemetry->attitude;
    messages.emplace_back(
        LiveChannel::kTransforms,
        frame_transform(tick.time, "world", "uav/base_link", tick.status.estimate, attitude));
    messages.emplace_back(LiveChannel::kPoseEstimate,
                          pose_in_frame(tick.time, "world", tick.status.estimate, attitude));
  }
  return messages;
}

ChannelMessage message_of(const MissionLogLine& line) {
  return {LiveChannel::kLog, log_line(line.time, FoxgloveLogLevel::kInfo, line.what, "mission")};
}

ChannelMessage message_of(const AnsweredCommand& answered) {
  return {LiveChannel::kCommands, json{{"time_s", answered.time},
                                       {"command", to_string(answered.command.kind)},
                                       {"accepted", answered.answer.accepted},
                                       {"reason", answered.answer.reason}}};
}

std::vector<ChannelMessage> messages_of(const UavTruth& truth) {
  constexpr double kTetherThickness = 0.01;  // m
  constexpr double kContactDiameter = 0.06;  // m
  const FoxgloveColor tether_color{0.95, 0.75, 0.1, 1.0};
  const FoxgloveColor contact_color{0.9, 0.2, 0.2, 1.0};
  ScenePrimitives tether;
  if (truth.tether.size() >= 2) {
    tether.lines.push_back(line_strip(truth.tether, kTetherThickness, tether_color));
    for (std::size_t n = 1; n + 1 < truth.tether.size(); ++n) {
      tether.spheres.push_back(sphere_primitive(truth.tether[n], kContactDiameter, contact_color));
    }
  }
  return {
      {LiveChannel::kPoseTruth, pose_in_frame(truth.time, "world", truth.position, truth.attitude)},
      {LiveChannel::kTether, scene_update({scene_entity(truth.time, "tether", tether)})}};
}

std::vector<ChannelMessage> messages_of(const PlannedRoute& plan) {
  constexpr double kPathThickness = 0.02;  // m
  constexpr double kMarkDiameter = 0.15;   // m
  const MissionRoute& route = plan.route;
  ScenePrimitives primitives;
  std::vector<Vec3> path;
  for (const PlannedWaypoint& waypoint : route.waypoints) path.push_back(waypoint.position);
  if (path.size() >= 2) {
    primitives.lines.push_back(line_strip(path, kPathThickness, {0.1, 0.8, 0.3, 1.0}));
  }
  primitives.spheres.push_back(
      sphere_primitive(route.viewpoint, kMarkDiameter, {0.2, 0.4, 1.0, 0.8}));
  primitives.spheres.push_back(
      sphere_primitive(route.task_point, kMarkDiameter, {0.9, 0.2, 0.8, 0.8}));
  const std::size_t contacts = route.waypoints.empty() || route.waypoints.back().stack.empty()
                                   ? 0
                                   : route.waypoints.back().contact_count();
  // The ranked viewpoints, the best green, the lowest utility red.
  ScenePrimitives ranked;
  double low = 0.0;
  double high = 0.0;
  for (std::size_t n = 0; n < route.ranked.size(); ++n) {
    low = n == 0 ? route.ranked[n].utility : std::min(low, route.ranked[n].utility);
    high = n == 0 ? route.ranked[n].utility : std::max(high, route.ranked[n].utility);
  }
  for (const RouteCandidate& candidate : route.ranked) {
    const double good = high > low ? (candidate.utility - low) / (high - low) : 1.0;
    ranked.spheres.push_back(
        sphere_primitive(candidate.position, 0.1, {1.0 - good, good, 0.1, 0.9}));
  }
  json front = json::array();
  for (const RouteCandidate& candidate : route.pareto_front) {
    front.push_back(candidate_json(candidate));
  }
  return {
      {LiveChannel::kPlan, scene_update({scene_entity(plan.time, "plan", primitives)})},
      {LiveChannel::kCandidates, scene_update({scene_entity(plan.time, "candidates", ranked)})},
      {LiveChannel::kPareto, json{{"time_s", plan.time}, {"task", plan.task}, {"front", front}}},
      {LiveChannel::kPlanReport, json{{"time_s", plan.time},
                                      {"task", plan.task},
                                      {"risk", route.risk},
                                      {"reward", route.reward},
                                      {"utility", route.utility},
                                      {"viewpoint", point_json(route.viewpoint)},
                                      {"task_point", point_json(route.task_point)},
                                      {"waypoints", route.waypoints.size()},
                                      {"contacts", contacts}}}};
}

}  // namespace tava
