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
};
inline constexpr std::size_t kLiveChannelCount = 5;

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

}  // namespace tava
