// Records the live bus to MCAP on its own thread: every channel of live_channels(), with its
// schema, and files attached (the scenario). The loop never waits on it: each topic reaches the
// recorder through a bounded queue, and a recorder that falls behind loses its oldest messages
// (counted). A write that fails (a full disk) stops the recording with an error; the flight
// goes on.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tava/io/mcap_writer.hpp"
#include "tava/runtime/control_loop.hpp"
#include "tava/runtime/live_channels.hpp"

namespace tava {

struct RecorderConfig {
  std::size_t queue = 8192;   // messages each topic keeps for the recorder: 400 s of ticks
  double drain_period = 0.1;  // seconds between the recorder's writes
  McapWriterConfig mcap;      // chunking and compression
};

// A file to carry in the recording.
struct RecordedFile {
  std::string name;        // e.g. the scenario's file name
  std::string media_type;  // e.g. "application/yaml"
  std::string data;
};

struct RecordingReport {
  std::string path;
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  std::uint64_t bytes = 0;  // of the file
  std::size_t dropped = 0;  // messages lost because the recorder fell behind
  std::string error;        // why the recording stopped early; empty when it did not
};

class Recorder {
 public:
  // Creates `path` (UsageError when it cannot be written: before anything flies), writes the
  // schemas, channels, `files` and the `initial` messages (time 0: the map's scene), and starts
  // recording what `bus` publishes. `bus` must outlive the recorder.
  Recorder(const std::filesystem::path& path, LiveBus& bus, const std::vector<RecordedFile>& files,
           const std::vector<ChannelMessage>& initial = {}, const RecorderConfig& config = {});
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Writes what is still queued and closes the file (the summary and footer). Call once the
  // loop has stopped publishing; later calls return the same report.
  RecordingReport finish();

 private:
  void run();
  // Takes every queued message and writes those whose time is complete; `last`: all of them.
  void drain(bool last = false);

  // A message taken from the bus, waiting until every message of its time has been taken.
  struct Held {
    double time = 0.0;
    ChannelMessage message;
  };

  std::filesystem::path path_;
  RecorderConfig config_;
  std::unique_ptr<McapWriter> writer_;
  std::vector<std::uint16_t> channel_ids_;  // by LiveChannel
  std::shared_ptr<Subscription<ControlTick>> ticks_;
  std::shared_ptr<Subscription<MissionLogLine>> log_;
  std::shared_ptr<Subscription<AnsweredCommand>> answers_;
  std::shared_ptr<Subscription<UavTruth>> truth_;
  std::shared_ptr<Subscription<PlannedRoute>> plans_;
  std::string error_;
  std::vector<Held> held_;
  std::optional<double> last_tick_;  // the time of the newest tick taken
  // Every message up to this time has been taken.
  double complete_until_ = -std::numeric_limits<double>::infinity();

  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool finished_ = false;
  RecordingReport report_;
  std::thread thread_;
};

}  // namespace tava
