// A writer of MCAP, the log format Foxglove and Lichtblick open and seek (mcap.dev/spec, major
// version 0). Messages go into zstd-compressed chunks, each followed by a message index per
// channel; close() writes the summary (schemas, channels, statistics, chunk and attachment
// indexes), the summary offsets and the footer, so a reader finds any time without a scan.
// Every CRC the format has is computed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace tava {

struct McapWriterConfig {
  std::size_t chunk_size = 1 << 20;  // uncompressed bytes of messages that close a chunk
  int zstd_level = 3;                // zstd's own default: fast, about 8x on tava's JSON
  std::string profile;               // the Header's profile: none (not a ROS profile)
  std::string library = "tava";      // the Header's library: who wrote the file
};

// What has been written so far.
struct McapCounts {
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  std::uint64_t attachments = 0;
  std::uint64_t bytes = 0;  // of the file, as written so far
};

class McapWriter {
 public:
  // Creates (or truncates) `path` and writes the magic and the Header. Throws IoError naming the
  // path when it cannot be written.
  explicit McapWriter(const std::filesystem::path& path, McapWriterConfig config = {});
  // Closes the file if close() was not called; a failure then is lost, so call close().
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // A schema (`encoding` e.g. "jsonschema") and its id, never 0.
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  // A channel on `schema` (0: none) whose messages are in `message_encoding` (e.g. "json").
  std::uint16_t add_channel(const std::string& topic, std::uint16_t schema,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  // One message; times in nanoseconds. Throws IoError when the file cannot be written (a full
  // disk); the writer is then closed and takes nothing more.
  void write(std::uint16_t channel, std::uint64_t log_time, std::uint64_t publish_time,
             std::string_view data);
  // A file carried in the log, e.g. the scenario it was flown in.
  void attach(const std::string& name, const std::string& media_type, std::string_view data,
              std::uint64_t log_time);
  // Writes the last chunk, the summary and the footer. Throws IoError when it cannot.
  void close();

  const McapCounts& counts() const { return counts_; }
  bool is_open() const { return open_; }

 private:
  struct Channel {
    std::uint16_t schema = 0;
    std::string topic;
    std::string encoding;
    std::map<std::string, std::string> metadata;
  };
  struct Schema {
    std::string name;
    std::string encoding;
    std::string data;
  };

  // Appends a record to the file, outside any chunk.
  void write_record(std::uint8_t opcode, const std::string& content);
  void write_bytes(std::string_view bytes);
  void flush_chunk();
  void fail(const std::string& what);

  std::filesystem::path path_;
  McapWriterConfig config_;
  std::ofstream out_;
  bool open_ = false;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;  // CRC32 of every byte written to the data section so far

  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::map<std::uint16_t, std::uint32_t> sequences_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t first_time_ = 0;
  std::uint64_t last_time_ = 0;

  // The chunk being filled: its records, and per channel (time, offset in the records).
  std::string chunk_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_ = 0;
  std::uint64_t chunk_end_ = 0;

  std::vector<std::string> chunk_indexes_;       // Chunk Index record contents
  std::vector<std::string> attachment_indexes_;  // Attachment Index record contents
  McapCounts counts_;
};

}  // namespace tava
