#include "tava/runtime/recorder.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <map>

#include "tava/core/error.hpp"
#include "tava/runtime/live_channels.hpp"

namespace tava {
namespace {

// Seconds on the mission's clock as MCAP's nanoseconds.
std::uint64_t nanoseconds(double seconds) {
  return seconds > 0.0 ? static_cast<std::uint64_t>(std::llround(seconds * 1e9)) : 0;
}

}  // namespace

Recorder::Recorder(const std::filesystem::path& path, LiveBus& bus,
                   const std::vector<RecordedFile>& files,
                   const std::vector<ChannelMessage>& initial, const RecorderConfig& config)
    : path_(path), config_(config) {
  writer_ = std::make_unique<McapWriter>(path, config.mcap);
  try {
    std::map<std::string, std::uint16_t> schemas;  // by name: channels of a type share one
    for (const ChannelSpec& channel : live_channels()) {
      auto [known, added] = schemas.try_emplace(channel.schema_name, 0);
      if (added) {
        known->second =
            writer_->add_schema(channel.schema_name, channel.schema_encoding, channel.schema);
      }
      const std::uint16_t schema = known->second;
      channel_ids_.push_back(writer_->add_channel(channel.topic, schema, channel.message_encoding));
    }
    for (const RecordedFile& file : files) {
      writer_->attach(file.name, file.media_type, file.data, 0);
    }
    for (const auto& [channel, message] : initial) {
      writer_->write(channel_ids_[static_cast<std::size_t>(channel)], 0, 0, message.dump());
    }
  } catch (const std::runtime_error& failure) {
    throw UsageError(failure.what());  // at the start, before anything flies
  }
  ticks_ = bus.ticks.subscribe(config.queue);
  log_ = bus.log.subscribe(config.queue);
  answers_ = bus.answers.subscribe(config.queue);
  truth_ = bus.truth.subscribe(config.queue);
  plans_ = bus.plans.subscribe(config.queue);
  report_.path = path.string();
  thread_ = std::thread([this] { run(); });
}

Recorder::~Recorder() { finish(); }

void Recorder::run() {
  const auto period = std::chrono::duration<double>(config_.drain_period);
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, period, [this] { return stopping_; });
    lock.unlock();
    drain();
    lock.lock();
  }
}

void Recorder::drain(bool last) {
  if (!error_.empty()) return;
  // A tick's messages are published in its turn: its answers and the simulator's truth before
  // the tick, its log lines and the plan it took after, all before the next tick. So once tick
  // K is taken (ticks first), everything at the time of the tick before it has been published
  // and is taken below: that time is how far this pass may write, and the rest waits, so that
  // no later pass writes an earlier time.
  const std::vector<ControlTick> ticks = ticks_->drain();
  if (!ticks.empty()) {
    if (ticks.size() >= 2) {
      complete_until_ = ticks[ticks.size() - 2].time;
    } else if (last_tick_) {
      complete_until_ = *last_tick_;
    }
    last_tick_ = ticks.back().time;
  }
  for (const MissionLogLine& line : log_->drain()) held_.push_back({line.time, message_of(line)});
  for (const AnsweredCommand& answered : answers_->drain()) {
    held_.push_back({answered.time, message_of(answered)});
  }
  for (const PlannedRoute& plan : plans_->drain()) {
    for (ChannelMessage& message : messages_of(plan))
      held_.push_back({plan.time, std::move(message)});
  }
  for (const UavTruth& truth : truth_->drain()) {
    for (ChannelMessage& message : messages_of(truth)) {
      held_.push_back({truth.time, std::move(message)});
    }
  }
  for (const ControlTick& tick : ticks) {
    for (ChannelMessage& message : messages_of(tick))
      held_.push_back({tick.time, std::move(message)});
  }
  std::stable_sort(held_.begin(), held_.end(),
                   [](const Held& a, const Held& b) { return a.time < b.time; });
  std::size_t written = 0;
  try {
    for (; written < held_.size(); ++written) {
      const Held& item = held_[written];
      if (!last && !(item.time <= complete_until_)) break;
      const std::uint64_t time = nanoseconds(item.time);
      writer_->write(channel_ids_[static_cast<std::size_t>(item.message.first)], time, time,
                     item.message.second.dump());
    }
    held_.erase(held_.begin(), held_.begin() + static_cast<std::ptrdiff_t>(written));
  } catch (const std::exception& failure) {
    error_ = failure.what();
    spdlog::error("recording stopped: {}", error_);
    // Nothing more is recorded; releasing the queues lets the loop publish to no one.
    held_.clear();
    ticks_.reset();
    log_.reset();
    answers_.reset();
    truth_.reset();
    plans_.reset();
  }
}

RecordingReport Recorder::finish() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (finished_) return report_;
    finished_ = true;
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
  drain(true);
  if (ticks_) {
    report_.dropped = ticks_->dropped() + log_->dropped() + answers_->dropped() +
                      truth_->dropped() + plans_->dropped();
  }
  if (error_.empty()) {
    try {
      writer_->close();
    } catch (const std::exception& failure) {
      error_ = failure.what();
      spdlog::error("recording: {}", error_);
    }
  }
  const McapCounts& counts = writer_->counts();
  report_.messages = counts.messages;
  report_.chunks = counts.chunks;
  report_.bytes = counts.bytes;
  report_.error = error_;
  return report_;
}

}  // namespace tava
