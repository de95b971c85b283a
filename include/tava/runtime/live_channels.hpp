// The channels of the live system: each topic, its schema and its encoding, and the messages a
// control tick, a log line and an answered command become. One registry, so the recorder (and
// the field server, which advertises the same channels) never disagree on a topic's meaning.
// Frames follow REP-105 names: world, uav/base_link.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "tava/runtime/control_loop.hpp"

namespace tava {

enum class LiveChannel : std::size_t {
  kTransforms,    // /tf: foxglove.FrameTransform, world to uav/base_link (the estimate)
  kPoseEstimate,  // /uav/pose_estimate: foxglove.PoseInFrame, the localized UAV
  kTelemetry,     // /telemetry: tava.Telemetry, the sample, the command sent, the follower
  kLog,           // /log: foxglove.Log, the mission's log
  kCommands,      // /mission/commands: tava.CommandAnswer, each operator command and its answer
  kPoseTruth,     // /uav/pose: foxglove.PoseInFrame, the simulator's true UAV
  kTether,        // /tether: foxglove.SceneUpdate, the true tether and its contacts
  kMapScene,      // /map/scene: foxglove.SceneUpdate, the map's objects (once, at the start)
  kPlan,          // /plan: foxglove.SceneUpdate, the path flown next, its viewpoint and task
  kPlanReport,    // /plan/report: tava.PlanSummary, the same plan's task, risk, reward, utility
  kCandidates,    // /candidates: foxglove.SceneUpdate, the plan's ranked viewpoints by utility
  kPareto,        // /candidates/pareto: tava.ParetoFront, the candidates' reward-risk front
};
inline constexpr std::size_t kLiveChannelCount = 12;

struct ChannelSpec {
  std::string topic;
  std::string schema_name;
  std::string schema_encoding = "jsonschema";
  std::string schema;  // the JSON Schema, as text
  std::string message_encoding = "json";
};

// Every channel, indexed by LiveChannel.
const std::vector<ChannelSpec>& live_channels();

// A message for a channel.
using ChannelMessage = std::pair<LiveChannel, nlohmann::json>;

// What a tick publishes: the telemetry always; the pose estimate and its transform while a leg
// is flown (before take-off there is no estimate to show).
std::vector<ChannelMessage> messages_of(const ControlTick& tick);
ChannelMessage message_of(const MissionLogLine& line);
ChannelMessage message_of(const AnsweredCommand& answered);
// The true pose, and the tether as a line strip with a sphere at each contact.
std::vector<ChannelMessage> messages_of(const UavTruth& truth);
// A plan taken: the path as a line strip, spheres at the viewpoint and the task; its summary;
// its ranked viewpoints as spheres coloured by utility; its Pareto front (empty unless asked).
std::vector<ChannelMessage> messages_of(const PlannedRoute& plan);

}  // namespace tava
