#include "tava/runtime/bus.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace tava {
namespace {

TEST(Topic, ASlowSubscriberLosesItsOldestMessagesAndNeverHoldsUpThePublisher) {
  Topic<int> topic;
  const auto slow = topic.subscribe(3);
  const auto fast = topic.subscribe(100);
  for (int i = 0; i < 10; ++i) topic.publish(i);
  EXPECT_EQ(slow->drain(), (std::vector<int>{7, 8, 9}));
  EXPECT_EQ(slow->dropped(), 7U);
  EXPECT_EQ(fast->pop(), 0);
  EXPECT_EQ(fast->drain().size(), 9U);
  EXPECT_EQ(fast->dropped(), 0U);
  EXPECT_FALSE(fast->pop().has_value());
}

TEST(Topic, AReleasedSubscriptionReceivesNothingMore) {
  Topic<int> topic;
  auto kept = topic.subscribe(10);
  {
    const auto gone = topic.subscribe(10);
    topic.publish(1);
    EXPECT_EQ(gone->drain(), std::vector<int>{1});
  }
  topic.publish(2);
  EXPECT_EQ(kept->drain(), (std::vector<int>{1, 2}));
}

TEST(Topic, PublishersAndSubscribersOnOtherThreadsLoseNothingThatFits) {
  Topic<int> topic;
  const auto subscriber = topic.subscribe(100000);
  std::vector<std::thread> publishers;
  publishers.reserve(4);
  for (int t = 0; t < 4; ++t) {
    publishers.emplace_back([&topic] {
      for (int i = 0; i < 5000; ++i) topic.publish(i);
    });
  }
  std::size_t received = 0;
  while (received < 20000) received += subscriber->drain().size();
  for (std::thread& publisher : publishers) publisher.join();
  EXPECT_EQ(received, 20000U);
  EXPECT_EQ(subscriber->dropped(), 0U);
}

}  // namespace
}  // namespace tava
