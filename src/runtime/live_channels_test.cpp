#include "tava/runtime/live_channels.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace tava {
namespace {

using nlohmann::json;

const json* find_message(const std::vector<ChannelMessage>& messages, LiveChannel channel) {
  for (const auto& [which, message] : messages) {
    if (which == channel) return &message;
  }
  return nullptr;
}

// A plan taken: its ranked viewpoints coloured from green (best utility) to red (lowest), and
// its Pareto front as the planner found it.
TEST(LiveChannels, APlanShowsItsRankedViewpointsAndItsParetoFront) {
  PlannedRoute plan;
  plan.time = 12.5;
  plan.task = "inspect";
  plan.route.viewpoint = Vec3(1.0, 2.0, 1.5);
  plan.route.ranked = {{Vec3(1.0, 2.0, 1.5), 0.8, 0.1, 8.0, 1.2},
                       {Vec3(1.5, 2.0, 1.5), 0.9, 0.3, 3.0, 1.9},
                       {Vec3(2.0, 2.0, 1.5), 1.0, 0.5, 2.0, 2.5}};
  plan.route.pareto_front = {plan.route.ranked[0], plan.route.ranked[2]};
  const std::vector<ChannelMessage> messages = messages_of(plan);

  const json* candidates = find_message(messages, LiveChannel::kCandidates);
  ASSERT_NE(candidates, nullptr);
  const json& spheres = (*candidates)["entities"][0]["spheres"];
  ASSERT_EQ(spheres.size(), 3U);
  EXPECT_DOUBLE_EQ(spheres[0]["color"]["g"].get<double>(), 1.0);  // the best
  EXPECT_DOUBLE_EQ(spheres[0]["color"]["r"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(spheres[2]["color"]["r"].get<double>(), 1.0);  // the lowest utility
  EXPECT_DOUBLE_EQ(spheres[1]["pose"]["position"]["x"].get<double>(), 1.5);

  const json* pareto = find_message(messages, LiveChannel::kPareto);
  ASSERT_NE(pareto, nullptr);
  EXPECT_EQ((*pareto)["task"], "inspect");
  EXPECT_DOUBLE_EQ((*pareto)["time_s"].get<double>(), 12.5);
  ASSERT_EQ((*pareto)["front"].size(), 2U);
  EXPECT_DOUBLE_EQ((*pareto)["front"][1]["reward"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ((*pareto)["front"][1]["path_length_m"].get<double>(), 2.5);

  const json* report = find_message(messages, LiveChannel::kPlanReport);
  ASSERT_NE(report, nullptr);
  EXPECT_EQ((*report)["viewpoint"], json::array({1.0, 2.0, 1.5}));
}

// Every channel has a topic, a schema that is JSON, and a unique topic.
TEST(LiveChannels, EveryChannelIsNamedOnceWithAJsonSchema) {
  ASSERT_EQ(live_channels().size(), kLiveChannelCount);
  std::set<std::string> topics;
  for (const ChannelSpec& channel : live_channels()) {
    EXPECT_TRUE(topics.insert(channel.topic).second) << channel.topic;
    EXPECT_TRUE(json::accept(channel.schema)) << channel.topic;
    EXPECT_EQ(channel.schema_encoding, "jsonschema");
    EXPECT_EQ(channel.message_encoding, "json");
  }
}

}  // namespace
}  // namespace tava
