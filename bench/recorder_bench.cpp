// The recorder's throughput: control ticks as the live channels' messages (telemetry, the
// estimate's transform and pose), written to MCAP in zstd chunks, beside the same JSON written as
// plain lines to a file (the cost of the bytes alone). Names are those scripts/bench_report.py
// reads.
//
//   BM_RecordTicksMcap        messages_of(tick) for 20 Hz ticks, serialized and written by
//                             McapWriter (1 MiB chunks, zstd level 3), closed at the end
//   BM_RecordTicksJsonLines   the same messages serialized and written as JSON lines
//
// items/s: messages per second; bytes/s: JSON bytes per second (before compression).

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tava/io/mcap_writer.hpp"
#include "tava/runtime/live_channels.hpp"

namespace tava {
namespace {

constexpr int kTicks = 2000;  // 100 s of the loop at 20 Hz

ControlTick tick_at(int n) {
  ControlTick tick;
  tick.time = 0.05 * n;
  Telemetry sample;
  sample.time = tick.time - 0.01;
  sample.arc_length = 2.0 + 0.001 * n;
  sample.elevation = 0.4 + 1e-4 * n;
  sample.azimuth = -0.3 + 2e-4 * n;
  sample.state = FlightState::kFlying;
  tick.telemetry = sample;
  tick.command.length_rate = 0.1;
  tick.command.elevation_rate = -0.02;
  tick.leg = 1;
  tick.status.waypoint = 3;
  tick.status.estimate = Vec3(1.0 + 0.001 * n, 2.0, 1.5);
  return tick;
}

std::filesystem::path scratch(const char* name) {
  return std::filesystem::temp_directory_path() / name;
}

void BM_RecordTicksMcap(benchmark::State& state) {
  const auto path = scratch("tava_bench_ticks.mcap");
  std::int64_t messages = 0;
  std::int64_t bytes = 0;
  for (auto _ : state) {
    McapWriter writer(path);
    std::vector<std::uint16_t> channels;
    for (const ChannelSpec& channel : live_channels()) {
      channels.push_back(writer.add_channel(
          channel.topic,
          writer.add_schema(channel.schema_name, channel.schema_encoding, channel.schema),
          channel.message_encoding));
    }
    for (int n = 0; n < kTicks; ++n) {
      const ControlTick tick = tick_at(n);
      for (const ChannelMessage& message : messages_of(tick)) {
        const std::string data = message.second.dump();
        const auto time = static_cast<std::uint64_t>(tick.time * 1e9);
        writer.write(channels[static_cast<std::size_t>(message.first)], time, time, data);
        ++messages;
        bytes += static_cast<std::int64_t>(data.size());
      }
    }
    writer.close();
    state.counters["file_bytes"] = static_cast<double>(writer.counts().bytes);
  }
  state.SetItemsProcessed(messages);
  state.SetBytesProcessed(bytes);
  std::filesystem::remove(path);
}
BENCHMARK(BM_RecordTicksMcap)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RecordTicksJsonLines(benchmark::State& state) {
  const auto path = scratch("tava_bench_ticks.jsonl");
  std::int64_t messages = 0;
  std::int64_t bytes = 0;
  for (auto _ : state) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    for (int n = 0; n < kTicks; ++n) {
      for (const ChannelMessage& message : messages_of(tick_at(n))) {
        const std::string data = message.second.dump();
        out << data << '\n';
        ++messages;
        bytes += static_cast<std::int64_t>(data.size());
      }
    }
    out.close();
    state.counters["file_bytes"] = static_cast<double>(std::filesystem::file_size(path));
  }
  state.SetItemsProcessed(messages);
  state.SetBytesProcessed(bytes);
  std::filesystem::remove(path);
}
BENCHMARK(BM_RecordTicksJsonLines)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace tava
