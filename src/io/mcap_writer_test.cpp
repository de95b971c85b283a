#include "tava/io/mcap_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>

#include "io/mcap_test_support.hpp"
#include "tava/core/error.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

using test_support::read_mcap;
using test_support::ReadMcap;

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("tava_mcap_" + name + ".mcap");
}

TEST(McapWriter, AnEmptyLogIsValid) {
  const auto path = scratch("empty");
  McapWriter(path).close();
  const ReadMcap read = read_mcap(path.string());
  EXPECT_TRUE(read.messages.empty());
  EXPECT_EQ(read.statistics_messages, 0U);
  EXPECT_EQ(read.statistics_chunks, 0U);
}

// Random messages on three channels in small chunks: every message comes back, in order, with
// its channel, sequence and time, and the summary's counts and indexes match what was written.
TEST(McapWriter, EveryMessageComesBackAndTheSummaryMatches) {
  Rng rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    SCOPED_TRACE(trial);
    const auto path = scratch("random");
    McapWriterConfig config;
    config.chunk_size = std::uniform_int_distribution<std::size_t>(64, 4096)(rng);
    McapWriter writer(path, config);
    const std::uint16_t schema = writer.add_schema("test.Thing", "jsonschema", "{}");
    const std::uint16_t channels[] = {writer.add_channel("/a", schema, "json"),
                                      writer.add_channel("/b", schema, "json"),
                                      writer.add_channel("/c", 0, "json", {{"k", "v"}})};
    writer.attach("scenario.yaml", "application/yaml", "name: x\n", 0);
    const int count = std::uniform_int_distribution<int>(1, 400)(rng);
    std::vector<test_support::ReadMessage> written;
    std::uint64_t time = 1000;
    std::map<std::uint16_t, std::uint32_t> sequence;
    for (int i = 0; i < count; ++i) {
      time += std::uniform_int_distribution<std::uint64_t>(0, 50'000'000)(rng);
      const std::uint16_t channel = channels[std::uniform_int_distribution<int>(0, 2)(rng)];
      const std::string data(std::uniform_int_distribution<std::size_t>(0, 300)(rng),
                             static_cast<char>('a' + i % 26));
      writer.write(channel, time, time, data);
      written.push_back({channel, sequence[channel]++, time, data});
    }
    writer.close();
    EXPECT_EQ(writer.counts().messages, static_cast<std::uint64_t>(count));
    EXPECT_EQ(writer.counts().bytes, std::filesystem::file_size(path));

    const ReadMcap read = read_mcap(path.string());
    ASSERT_EQ(read.messages.size(), written.size());
    for (std::size_t i = 0; i < written.size(); ++i) {
      EXPECT_EQ(read.messages[i].channel, written[i].channel);
      EXPECT_EQ(read.messages[i].sequence, written[i].sequence);
      EXPECT_EQ(read.messages[i].log_time, written[i].log_time);
      EXPECT_EQ(read.messages[i].data, written[i].data);
    }
    EXPECT_EQ(read.statistics_messages, static_cast<std::uint64_t>(count));
    EXPECT_EQ(read.statistics_chunks, writer.counts().chunks);
    EXPECT_EQ(read.chunk_indexes, writer.counts().chunks);
    std::uint64_t per_channel = 0;
    for (const auto& [channel, n] : read.statistics_per_channel) per_channel += n;
    EXPECT_EQ(per_channel, static_cast<std::uint64_t>(count));
    EXPECT_EQ(read.channels.at(channels[2]), "/c");
    EXPECT_EQ(read.attachments.at("scenario.yaml"), "name: x\n");
    std::filesystem::remove(path);
  }
}

TEST(McapWriter, AnUnwritablePathIsAUsageError) {
  EXPECT_THROW(McapWriter("/nonexistent-folder/x.mcap"), UsageError);
}

// A full disk: the write that fails throws, and the writer takes nothing more.
TEST(McapWriter, AFullDiskStopsTheWriterWithAnError) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  McapWriterConfig config;
  config.chunk_size = 1024;
  McapWriter writer("/dev/full", config);
  const std::uint16_t channel = writer.add_channel("/a", 0, "json");
  bool failed = false;
  for (int i = 0; i < 10000 && !failed; ++i) {
    try {
      writer.write(channel, static_cast<std::uint64_t>(i), 0, std::string(512, 'x'));
    } catch (const std::runtime_error& error) {
      failed = true;
      EXPECT_NE(std::string(error.what()).find("/dev/full"), std::string::npos) << error.what();
    }
  }
  EXPECT_TRUE(failed);
  EXPECT_FALSE(writer.is_open());
}

TEST(McapWriter, AChannelOnAnUnknownSchemaIsRefused) {
  const auto path = scratch("unknown-schema");
  McapWriter writer(path);
  EXPECT_THROW(writer.add_channel("/a", 3, "json"), std::invalid_argument);
  writer.close();
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tava
