#include "tava/runtime/recorder.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>

#include "tava/core/error.hpp"
#include "tava/runtime/live_channels.hpp"

namespace tava {
namespace {

// Seconds on the mission's clock as MCAP's nanoseconds.
std::uint64_t nanoseconds(double seconds) {
  return seconds > 0.0 ? static_cast<std::uint64_t>(std::llround(seconds * 1e9)) : 0;
}

struct Pending {
  double time = 0.0;
  ChannelMessage message;
};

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

void Recorder::drain() {
  if (!error_.empty()) return;
  // Log lines, answers, plans and truth first, ticks last: each of those is published in a tick's
  // turn before the next tick, so every one taken here has an earlier or the same tick taken too,
  // and no later pass writes an earlier time.
  std::vector<Pending> pending;
  for (const MissionLogLine& line : log_->drain()) pending.push_back({line.time, message_of(line)});
  for (const AnsweredCommand& answered : answers_->drain()) {
    pending.push_back({answered.time, message_of(answered)});
  }
  for (const PlannedRoute& plan : plans_->drain()) {
    for (ChannelMessage& message : messages_of(plan)) {
      pending.push_back({plan.time, std::move(message)});
    }
  }
  for (const UavTruth& truth : truth_->drain()) {
    for (ChannelMessage& message : messages_of(truth)) {
      pending.push_back({truth.time, std::move(message)});
    }
  }
  for (const ControlTick& tick : ticks_->drain()) {
    for (ChannelMessage& message : messages_of(tick)) {
      pending.push_back({tick.time, std::move(message)});
    }
  }
  std::stable_sort(pending.begin(), pending.end(),
                   [](const Pending& a, const Pending& b) { return a.time < b.time; });
  try {
    for (const Pending& item : pending) {
      const std::uint64_t time = nanoseconds(item.time);
      writer_->write(channel_ids_[static_cast<std::size_t>(item.message.first)], time, time,
                     item.message.second.dump());
    }
  } catch (const std::exception& failure) {
    error_ = failure.what();
    spdlog::error("recording stopped: {}", error_);
    // Nothing more is recorded; releasing the queues lets the loop publish to no one.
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
  drain();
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
