#include "map/lzf.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "map/reader_test_support.hpp"

namespace tava {
namespace {

using test_support::lzf_compress_reference;

// The LZF codec belongs to PCD's binary_compressed data, hence the suite names.
TEST(PcdLzf, DecompressesWhatTheReferenceCompressorWrites) {
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> byte(0, 3);  // few symbols: many matches, some long
  for (const std::size_t size : {0U, 1U, 2U, 3U, 33U, 300U, 5000U, 20000U}) {
    std::string input;
    for (std::size_t i = 0; i < size; ++i) {
      input += static_cast<char>(i % 700 < 500 ? 'a' + byte(rng) : 'z');
    }
    const std::string compressed = lzf_compress_reference(input);
    EXPECT_EQ(lzf_decompress(compressed, input.size()), input) << "size " << size;
  }
}

TEST(PcdLzf, ReadsLiteralsRunsAndLongReferences) {
  // "ab" as literals; a reference one back of 3 + 2 = 5 bytes (overlapping: "bbbbb"); then a
  // long reference: length code 7 + 10 = 17, so 19 bytes from 7 back.
  const std::string stream(
      "\x01"
      "ab"
      "\x60\x00"
      "\xe0\x0a\x06",
      8);
  const std::string expected = "abbbbbb" + std::string("abbbbbbabbbbbbabbbb");
  EXPECT_EQ(lzf_decompress(stream, expected.size()), expected);
}

TEST(PcdLzf, RefusesDamagedStreams) {
  const auto offset_of_error = [](const std::string& stream, std::size_t size) -> long {
    try {
      lzf_decompress(stream, size);
    } catch (const LzfError& error) {
      return static_cast<long>(error.offset());
    }
    return -1;
  };
  EXPECT_EQ(offset_of_error(std::string("\x03"
                                        "ab",
                                        3),
                            4),
            0);  // literals cut
  EXPECT_EQ(offset_of_error(std::string("\x00"
                                        "a"
                                        "\x20",
                                        3),
                            3),
            2);  // no distance
  EXPECT_EQ(offset_of_error(std::string("\x00"
                                        "a"
                                        "\xe0\x01",
                                        4),
                            12),
            2);  // no distance
  EXPECT_EQ(offset_of_error(std::string("\x00"
                                        "a"
                                        "\x20\x01",
                                        4),
                            4),
            2);  // before start
  EXPECT_EQ(offset_of_error(std::string("\x01"
                                        "ab",
                                        3),
                            1),
            0);  // too long
  EXPECT_EQ(offset_of_error(std::string("\x00"
                                        "a"
                                        "\x20\x00",
                                        4),
                            2),
            2);  // too long
  EXPECT_EQ(offset_of_error(std::string("\x01"
                                        "ab",
                                        3),
                            5),
            3);  // too short
  EXPECT_EQ(offset_of_error("", 1), 0);
  EXPECT_EQ(lzf_decompress("", 0), "");
}

}  // namespace
}  // namespace tava
