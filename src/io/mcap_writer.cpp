#include "tava/io/mcap_writer.hpp"

#include <zlib.h>
#include <zstd.h>

#include <stdexcept>
#include <utility>

#include "tava/core/error.hpp"

namespace tava {
namespace {

// The record opcodes of the MCAP specification.
enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

constexpr std::string_view kMcapMagic("\x89MCAP0\r\n", 8);

// Little-endian fields, strings (uint32 length + bytes) and records (opcode, uint64 length).
void put(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}
void put8(std::string& out, std::uint8_t value) { put(out, value, 1); }
void put16(std::string& out, std::uint16_t value) { put(out, value, 2); }
void put32(std::string& out, std::uint32_t value) { put(out, value, 4); }
void put64(std::string& out, std::uint64_t value) { put(out, value, 8); }
void put_string(std::string& out, std::string_view text) {
  put32(out, static_cast<std::uint32_t>(text.size()));
  out.append(text);
}
// A map or array: its uint32 byte length, then its entries.
void put_sized(std::string& out, const std::string& entries) { put_string(out, entries); }
void put_record(std::string& out, std::uint8_t opcode, std::string_view content) {
  put8(out, opcode);
  put64(out, content.size());
  out.append(content);
}
std::string record(std::uint8_t opcode, std::string_view content) {
  std::string out;
  put_record(out, opcode, content);
  return out;
}

std::uint32_t crc32_of(std::uint32_t crc, std::string_view bytes) {
  return static_cast<std::uint32_t>(
      crc32(crc, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

std::string schema_content(std::uint16_t id, const std::string& name, const std::string& encoding,
                           const std::string& data) {
  std::string content;
  put16(content, id);
  put_string(content, name);
  put_string(content, encoding);
  put_string(content, data);
  return content;
}

std::string channel_content(std::uint16_t id, std::uint16_t schema, const std::string& topic,
                            const std::string& encoding,
                            const std::map<std::string, std::string>& metadata) {
  std::string content;
  put16(content, id);
  put16(content, schema);
  put_string(content, topic);
  put_string(content, encoding);
  std::string entries;
  for (const auto& [key, value] : metadata) {
    put_string(entries, key);
    put_string(entries, value);
  }
  put_sized(content, entries);
  return content;
}

}  // namespace

McapWriter::McapWriter(const std::filesystem::path& path, McapWriterConfig config)
    : path_(path), config_(std::move(config)) {
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw UsageError(path.string() + ": cannot write");
  open_ = true;
  write_bytes(kMcapMagic);
  std::string header;
  put_string(header, config_.profile);
  put_string(header, config_.library);
  write_record(kHeader, header);
}

McapWriter::~McapWriter() {
  if (!open_) return;
  try {
    close();
  } catch (const std::exception&) {
    // Nothing to tell from a destructor; callers who care call close().
  }
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::string& data) {
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  schemas_[id] = Schema{name, encoding, data};
  // Written outside the chunks, before any message: a reader that streams the file meets every
  // schema and channel before the first message that needs it.
  write_record(kSchema, schema_content(id, name, encoding, data));
  return id;
}

std::uint16_t McapWriter::add_channel(const std::string& topic, std::uint16_t schema,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  if (schema != 0 && schemas_.count(schema) == 0) {
    throw std::invalid_argument("McapWriter: channel " + topic + " names an unknown schema");
  }
  const auto id = static_cast<std::uint16_t>(channels_.size() + 1);
  channels_[id] = Channel{schema, topic, message_encoding, metadata};
  write_record(kChannel, channel_content(id, schema, topic, message_encoding, metadata));
  return id;
}

void McapWriter::write(std::uint16_t channel, std::uint64_t log_time, std::uint64_t publish_time,
                       std::string_view data) {
  if (!open_) throw std::logic_error("McapWriter: write after close");
  if (channels_.count(channel) == 0) throw std::invalid_argument("McapWriter: unknown channel");
  if (counts_.messages == 0 || log_time < first_time_) first_time_ = log_time;
  if (counts_.messages == 0 || log_time > last_time_) last_time_ = log_time;
  if (chunk_.empty() || log_time < chunk_start_) chunk_start_ = log_time;
  if (chunk_.empty() || log_time > chunk_end_) chunk_end_ = log_time;

  chunk_index_[channel].emplace_back(log_time, chunk_.size());
  std::string content;
  put16(content, channel);
  put32(content, sequences_[channel]++);
  put64(content, log_time);
  put64(content, publish_time);
  content.append(data);
  put_record(chunk_, kMessage, content);
  ++channel_counts_[channel];
  ++counts_.messages;
  if (chunk_.size() >= config_.chunk_size) flush_chunk();
}

void McapWriter::attach(const std::string& name, const std::string& media_type,
                        std::string_view data, std::uint64_t log_time) {
  if (!open_) throw std::logic_error("McapWriter: attach after close");
  std::string content;
  put64(content, log_time);
  put64(content, log_time);  // create_time: the file is read when it is attached
  put_string(content, name);
  put_string(content, media_type);
  put64(content, data.size());
  content.append(data);
  put32(content, crc32_of(0, content));
  const std::uint64_t start = offset_;
  write_record(kAttachment, content);

  std::string index;
  put64(index, start);
  put64(index, offset_ - start);
  put64(index, log_time);
  put64(index, log_time);
  put64(index, data.size());
  put_string(index, name);
  put_string(index, media_type);
  attachment_indexes_.push_back(std::move(index));
  ++counts_.attachments;
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  std::string compressed(ZSTD_compressBound(chunk_.size()), '\0');
  const std::size_t size = ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(),
                                         chunk_.size(), config_.zstd_level);
  if (ZSTD_isError(size) != 0U) {
    fail(std::string("zstd: ") + ZSTD_getErrorName(size));
  }
  compressed.resize(size);

  std::string content;
  put64(content, chunk_start_);
  put64(content, chunk_end_);
  put64(content, chunk_.size());
  put32(content, crc32_of(0, chunk_));
  put_string(content, "zstd");
  put64(content, compressed.size());
  content.append(compressed);
  const std::uint64_t chunk_offset = offset_;
  write_record(kChunk, content);
  const std::uint64_t chunk_length = offset_ - chunk_offset;

  std::string offsets;
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    put16(offsets, channel);
    put64(offsets, offset_);
    std::string index;
    put16(index, channel);
    std::string pairs;
    for (const auto& [time, position] : entries) {
      put64(pairs, time);
      put64(pairs, position);
    }
    put_sized(index, pairs);
    write_record(kMessageIndex, index);
  }

  std::string chunk_index;
  put64(chunk_index, chunk_start_);
  put64(chunk_index, chunk_end_);
  put64(chunk_index, chunk_offset);
  put64(chunk_index, chunk_length);
  put_sized(chunk_index, offsets);
  put64(chunk_index, offset_ - indexes_start);
  put_string(chunk_index, "zstd");
  put64(chunk_index, compressed.size());
  put64(chunk_index, chunk_.size());
  chunk_indexes_.push_back(std::move(chunk_index));

  chunk_.clear();
  chunk_index_.clear();
  ++counts_.chunks;
}

void McapWriter::close() {
  if (!open_) return;
  flush_chunk();
  std::string data_end;
  put32(data_end, data_crc_);  // of every byte before this record
  write_record(kDataEnd, data_end);

  // The summary: each group of records, and where it starts.
  const std::uint64_t summary_start = offset_;
  std::string summary;
  std::string offsets;
  const auto group = [&](std::uint8_t opcode, const std::vector<std::string>& contents) {
    if (contents.empty()) return;
    const std::uint64_t start = summary_start + summary.size();
    for (const std::string& content : contents) put_record(summary, opcode, content);
    std::string offset;
    put8(offset, opcode);
    put64(offset, start);
    put64(offset, summary_start + summary.size() - start);
    put_record(offsets, kSummaryOffset, offset);
  };
  std::vector<std::string> schemas;
  for (const auto& [id, schema] : schemas_) {
    schemas.push_back(schema_content(id, schema.name, schema.encoding, schema.data));
  }
  std::vector<std::string> channels;
  for (const auto& [id, channel] : channels_) {
    channels.push_back(
        channel_content(id, channel.schema, channel.topic, channel.encoding, channel.metadata));
  }
  std::string statistics;
  put64(statistics, counts_.messages);
  put16(statistics, static_cast<std::uint16_t>(schemas_.size()));
  put32(statistics, static_cast<std::uint32_t>(channels_.size()));
  put32(statistics, static_cast<std::uint32_t>(counts_.attachments));
  put32(statistics, 0);  // metadata records
  put32(statistics, static_cast<std::uint32_t>(counts_.chunks));
  put64(statistics, first_time_);
  put64(statistics, last_time_);
  std::string per_channel;
  for (const auto& [channel, count] : channel_counts_) {
    put16(per_channel, channel);
    put64(per_channel, count);
  }
  put_sized(statistics, per_channel);

  group(kSchema, schemas);
  group(kChannel, channels);
  group(kStatistics, {statistics});
  group(kChunkIndex, chunk_indexes_);
  group(kAttachmentIndex, attachment_indexes_);

  const std::uint64_t summary_offset_start = summary_start + summary.size();
  std::string tail = summary + offsets;
  std::string footer;
  put64(footer, summary_start);
  put64(footer, summary_offset_start);
  // The summary CRC covers the summary, its offsets and the footer up to this field.
  std::string covered = tail;
  put8(covered, kFooter);
  put64(covered, footer.size() + 4);
  covered += footer;
  put32(footer, crc32_of(0, covered));
  put_record(tail, kFooter, footer);
  tail.append(kMcapMagic);
  write_bytes(tail);

  out_.flush();
  out_.close();
  open_ = false;
  if (!out_) throw std::runtime_error(path_.string() + ": cannot write the end of the recording");
}

void McapWriter::write_record(std::uint8_t opcode, const std::string& content) {
  write_bytes(record(opcode, content));
}

void McapWriter::write_bytes(std::string_view bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) fail("cannot write (is the disk full?)");
  data_crc_ = crc32_of(data_crc_, bytes);
  offset_ += bytes.size();
  counts_.bytes = offset_;
}

void McapWriter::fail(const std::string& what) {
  open_ = false;
  out_.close();
  throw std::runtime_error(path_.string() + ": " + what);
}

}  // namespace tava
