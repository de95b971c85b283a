// The in-process bus: typed topics, each subscriber with its own bounded queue. Publishing never
// waits on a subscriber: a full queue loses its oldest message (and counts it), so a slow
// subscriber (a recorder, a network client) can never hold up the control loop.
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace tava {

template <typename Message>
class Subscription {
 public:
  explicit Subscription(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {}

  // The oldest message not yet taken, if any.
  std::optional<Message> pop() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.empty()) return std::nullopt;
    Message message = std::move(queue_.front());
    queue_.pop_front();
    return message;
  }
  // Every message not yet taken, oldest first.
  std::vector<Message> drain() {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Message> messages(std::make_move_iterator(queue_.begin()),
                                  std::make_move_iterator(queue_.end()));
    queue_.clear();
    return messages;
  }
  // Messages lost because the queue was full.
  std::size_t dropped() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
  }
  void push(const Message& message) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.size() == capacity_) {
      queue_.pop_front();
      ++dropped_;
    }
    queue_.push_back(message);
  }

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::deque<Message> queue_;
  std::size_t dropped_ = 0;
};

template <typename Message>
class Topic {
 public:
  // A new subscriber that keeps the newest `capacity` messages; it stops receiving when the
  // returned pointer is released.
  std::shared_ptr<Subscription<Message>> subscribe(std::size_t capacity) {
    auto subscription = std::make_shared<Subscription<Message>>(capacity);
    const std::lock_guard<std::mutex> lock(mutex_);
    subscribers_.push_back(subscription);
    return subscription;
  }
  void publish(const Message& message) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = subscribers_.begin(); it != subscribers_.end();) {
      if (const std::shared_ptr<Subscription<Message>> subscriber = it->lock()) {
        subscriber->push(message);
        ++it;
      } else {
        it = subscribers_.erase(it);
      }
    }
  }

 private:
  std::mutex mutex_;
  std::vector<std::weak_ptr<Subscription<Message>>> subscribers_;
};

}  // namespace tava
