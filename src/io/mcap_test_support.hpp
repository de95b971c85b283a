// An MCAP reader for the tests, written from the specification apart from the writer: it walks
// the file record by record, checks every length, offset and CRC the writer claims, and returns
// what it found. Any inconsistency is a test failure.
#pragma once

#include <gtest/gtest.h>
#include <zlib.h>
#include <zstd.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace tava::test_support {

struct ReadMessage {
  std::uint16_t channel = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::string data;
};

struct ReadMcap {
  std::map<std::uint16_t, std::string> schemas;    // id: name
  std::map<std::uint16_t, std::string> channels;   // id: topic
  std::vector<ReadMessage> messages;               // in file order, from the chunks
  std::map<std::string, std::string> attachments;  // name: data
  std::uint64_t statistics_messages = 0;
  std::uint32_t statistics_chunks = 0;
  std::map<std::uint16_t, std::uint64_t> statistics_per_channel;
  std::size_t chunk_indexes = 0;
};

// Little-endian fields from a byte string, with bounds checks.
class McapCursor {
 public:
  McapCursor(const std::string& bytes, std::size_t at, std::size_t end)
      : bytes_(bytes), at_(at), end_(end) {}
  std::uint64_t u(int size) {
    if (at_ + static_cast<std::size_t>(size) > end_) {
      ADD_FAILURE() << "field past the end of its record at byte " << at_;
      at_ = end_;
      return 0;
    }
    std::uint64_t value = 0;
    for (int i = 0; i < size; ++i) {
      value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[at_ + i])) << (8 * i);
    }
    at_ += static_cast<std::size_t>(size);
    return value;
  }
  std::string bytes(std::uint64_t size) {
    if (at_ + size > end_) {
      ADD_FAILURE() << "bytes past the end of their record at byte " << at_;
      at_ = end_;
      return "";
    }
    std::string out = bytes_.substr(at_, size);
    at_ += size;
    return out;
  }
  std::string string() { return bytes(u(4)); }
  std::size_t at() const { return at_; }
  bool done() const { return at_ >= end_; }

 private:
  const std::string& bytes_;
  std::size_t at_;
  std::size_t end_;
};

inline std::uint32_t crc_of(const std::string& bytes, std::size_t from, std::size_t to) {
  return static_cast<std::uint32_t>(
      crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + from), static_cast<uInt>(to - from)));
}

inline ReadMcap read_mcap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string file = text.str();
  const std::string magic("\x89MCAP0\r\n", 8);
  ReadMcap read;
  if (file.size() < 2 * magic.size() || file.compare(0, 8, magic) != 0 ||
      file.compare(file.size() - 8, 8, magic) != 0) {
    ADD_FAILURE() << path << ": no MCAP magic at both ends";
    return read;
  }
  // The footer: the last record before the trailing magic, 8 + 8 + 4 bytes of content.
  const std::size_t footer = file.size() - 8 - (1 + 8 + 20);
  McapCursor tail(file, footer, file.size() - 8);
  EXPECT_EQ(tail.u(1), 0x02U);
  EXPECT_EQ(tail.u(8), 20U);
  const std::uint64_t summary_start = tail.u(8);
  const std::uint64_t summary_offset_start = tail.u(8);
  const std::uint32_t summary_crc = static_cast<std::uint32_t>(tail.u(4));
  EXPECT_EQ(summary_crc, crc_of(file, summary_start, footer + 1 + 8 + 16));

  // The data section, record by record, up to Data End.
  std::map<std::uint16_t, std::uint32_t> next_sequence;
  std::vector<std::uint64_t> chunk_offsets;
  std::size_t at = 8;
  bool data_end = false;
  while (at < summary_start && !data_end) {
    McapCursor head(file, at, file.size());
    const auto opcode = static_cast<std::uint8_t>(head.u(1));
    const std::uint64_t length = head.u(8);
    const std::size_t content = head.at();
    McapCursor record(file, content, content + length);
    switch (opcode) {
      case 0x01:  // Header
        record.string();
        EXPECT_EQ(record.string(), "tava");
        break;
      case 0x03: {  // Schema
        const auto id = static_cast<std::uint16_t>(record.u(2));
        read.schemas[id] = record.string();
        break;
      }
      case 0x04: {  // Channel
        const auto id = static_cast<std::uint16_t>(record.u(2));
        const auto schema = static_cast<std::uint16_t>(record.u(2));
        EXPECT_TRUE(schema == 0 || read.schemas.count(schema) == 1) << "schema before channel";
        read.channels[id] = record.string();
        break;
      }
      case 0x06: {  // Chunk
        chunk_offsets.push_back(at);
        const std::uint64_t start = record.u(8);
        const std::uint64_t end = record.u(8);
        const std::uint64_t size = record.u(8);
        const auto crc = static_cast<std::uint32_t>(record.u(4));
        EXPECT_EQ(record.string(), "zstd");
        const std::string compressed = record.bytes(record.u(8));
        std::string records(size, '\0');
        const std::size_t got =
            ZSTD_decompress(records.data(), size, compressed.data(), compressed.size());
        EXPECT_EQ(got, size) << "chunk at " << at << " decompresses to its size";
        EXPECT_EQ(crc_of(records, 0, records.size()), crc);
        McapCursor inner(records, 0, records.size());
        while (!inner.done()) {
          EXPECT_EQ(inner.u(1), 0x05U) << "only messages in a chunk";
          const std::uint64_t message_length = inner.u(8);
          const std::size_t message_start = inner.at();
          McapCursor message(records, message_start, message_start + message_length);
          ReadMessage read_message;
          read_message.channel = static_cast<std::uint16_t>(message.u(2));
          read_message.sequence = static_cast<std::uint32_t>(message.u(4));
          read_message.log_time = message.u(8);
          message.u(8);
          read_message.data =
              records.substr(message.at(), message_start + message_length - message.at());
          EXPECT_EQ(read_message.sequence, next_sequence[read_message.channel]++);
          EXPECT_GE(read_message.log_time, start);
          EXPECT_LE(read_message.log_time, end);
          EXPECT_EQ(read.channels.count(read_message.channel), 1U) << "channel before message";
          read.messages.push_back(std::move(read_message));
          inner.bytes(message_length);
        }
        break;
      }
      case 0x07:  // Message Index: checked against the chunk index below
        break;
      case 0x09: {  // Attachment
        record.u(8);
        record.u(8);
        const std::string name = record.string();
        record.string();
        read.attachments[name] = record.bytes(record.u(8));
        EXPECT_EQ(record.u(4), crc_of(file, content, content + length - 4));
        break;
      }
      case 0x0F:  // Data End
        EXPECT_EQ(record.u(4), crc_of(file, 0, at));
        data_end = true;
        break;
      default:
        ADD_FAILURE() << "unexpected record " << int(opcode) << " in the data section";
    }
    at = content + length;
  }
  EXPECT_TRUE(data_end);
  EXPECT_EQ(at, summary_start);

  // The summary: statistics and chunk indexes, each group where the summary offsets say.
  std::map<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>> groups;
  for (std::size_t offset = summary_offset_start; offset < footer;) {
    McapCursor record(file, offset, footer);
    EXPECT_EQ(record.u(1), 0x0EU);
    const std::uint64_t length = record.u(8);
    const auto opcode = static_cast<std::uint8_t>(record.u(1));
    const std::uint64_t start = record.u(8);
    groups[opcode] = {start, record.u(8)};
    offset += 9 + length;
  }
  for (std::size_t offset = summary_start; offset < summary_offset_start;) {
    McapCursor head(file, offset, summary_offset_start);
    const auto opcode = static_cast<std::uint8_t>(head.u(1));
    const std::uint64_t length = head.u(8);
    const std::size_t content = head.at();
    EXPECT_EQ(groups.count(opcode), 1U) << "record " << int(opcode) << " in no group";
    const auto& [group_start, group_length] = groups[opcode];
    EXPECT_GE(offset, group_start);
    EXPECT_LE(content + length, group_start + group_length);
    McapCursor record(file, content, content + length);
    if (opcode == 0x0B) {
      read.statistics_messages = record.u(8);
      record.u(2);
      record.u(4);
      record.u(4);
      record.u(4);
      read.statistics_chunks = static_cast<std::uint32_t>(record.u(4));
      record.u(8);
      record.u(8);
      const std::uint64_t map_size = record.u(4);
      for (std::uint64_t i = 0; i < map_size; i += 10) {
        const auto channel = static_cast<std::uint16_t>(record.u(2));
        read.statistics_per_channel[channel] = record.u(8);
      }
    } else if (opcode == 0x08) {
      record.u(8);
      record.u(8);
      const std::uint64_t chunk_start = record.u(8);
      EXPECT_LT(read.chunk_indexes, chunk_offsets.size());
      if (read.chunk_indexes < chunk_offsets.size()) {
        EXPECT_EQ(chunk_start, chunk_offsets[read.chunk_indexes]);
      }
      record.u(8);
      const std::uint64_t map_size = record.u(4);
      for (std::uint64_t i = 0; i < map_size; i += 10) {
        record.u(2);
        const std::uint64_t index_offset = record.u(8);
        EXPECT_EQ(static_cast<unsigned char>(file[index_offset]), 0x07) << "a message index";
      }
      ++read.chunk_indexes;
    }
    offset = content + length;
  }
  return read;
}

}  // namespace tava::test_support
