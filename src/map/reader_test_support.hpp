// Helpers for the file readers' tests (header only): scratch files, little- and big-endian
// bytes, a reference LZF compressor, and the "every prefix" truncation check.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <string_view>
#include <type_traits>

#include "tava/core/error.hpp"

namespace tava::test_support {

// A fresh directory under the system's temporary directory, removed with everything in it.
class ScratchDir {
 public:
  ScratchDir() {
    std::random_device entropy;
    path_ = std::filesystem::temp_directory_path() /
            ("tava-readers-" + std::to_string(entropy()) + "-" + std::to_string(entropy()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string path(const std::string& name) const { return (path_ / name).string(); }
  // Writes the bytes to `name` and returns its path.
  std::string write(const std::string& name, std::string_view bytes) const {
    std::string file = path(name);
    std::ofstream(file, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return file;
  }

 private:
  std::filesystem::path path_;
};

enum class Endian { kLittle, kBig };

// Appends an arithmetic value's bytes in the given order.
template <typename Number>
void append_bytes(std::string& bytes, Number value, Endian endian = Endian::kLittle) {
  static_assert(std::is_arithmetic_v<Number>);
  using Bits = std::conditional_t<
      sizeof(Number) == 1, std::uint8_t,
      std::conditional_t<sizeof(Number) == 2, std::uint16_t,
                         std::conditional_t<sizeof(Number) == 4, std::uint32_t, std::uint64_t>>>;
  const auto bits = std::bit_cast<Bits>(value);
  for (std::size_t i = 0; i < sizeof(Number); ++i) {
    const std::size_t shift = 8 * (endian == Endian::kLittle ? i : sizeof(Number) - 1 - i);
    bytes.push_back(static_cast<char>((bits >> shift) & 0xFFU));
  }
}

// A slow, obviously correct LZF compressor: at each position the longest earlier match of 3
// to 264 bytes within 8192 bytes becomes a back reference, everything else literal runs.
inline std::string lzf_compress_reference(std::string_view input) {
  std::string output;
  std::string literals;
  const auto flush_literals = [&] {
    for (std::size_t at = 0; at < literals.size(); at += 32) {
      const std::size_t run = std::min<std::size_t>(32, literals.size() - at);
      output.push_back(static_cast<char>(run - 1));
      output.append(literals, at, run);
    }
    literals.clear();
  };
  std::size_t position = 0;
  while (position < input.size()) {
    std::size_t best_length = 0;
    std::size_t best_distance = 0;
    for (std::size_t distance = 1; distance <= std::min<std::size_t>(position, 8192); ++distance) {
      std::size_t length = 0;
      while (length < 264 && position + length < input.size() &&
             input[position + length] == input[position + length - distance]) {
        ++length;
      }
      if (length > best_length) {
        best_length = length;
        best_distance = distance;
      }
    }
    if (best_length < 3) {
      literals.push_back(input[position++]);
      continue;
    }
    flush_literals();
    const std::size_t length_code = best_length - 2;
    const std::size_t distance_code = best_distance - 1;
    if (length_code < 7) {
      output.push_back(static_cast<char>((length_code << 5) | (distance_code >> 8)));
    } else {
      output.push_back(static_cast<char>((7U << 5) | (distance_code >> 8)));
      output.push_back(static_cast<char>(length_code - 7));
    }
    output.push_back(static_cast<char>(distance_code & 0xFFU));
    position += best_length;
  }
  flush_literals();
  return output;
}

// Cuts `bytes` at every length from 0 to its size - 1: each prefix must make `parse` throw
// InputError or, where what is cut cannot be told from a complete file (a final line break),
// give exactly `full`. Any other exception fails the test; a crash fails it harder. Returns how
// many prefixes parsed.
template <typename Parse, typename Result>
std::size_t expect_every_prefix_fails_or_is_whole(const std::string& bytes, Parse parse,
                                                  const Result& full) {
  std::size_t parsed = 0;
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    try {
      const Result result = parse(bytes.substr(0, length));
      EXPECT_EQ(result, full) << "a prefix of " << length << " bytes parsed to something else";
      ++parsed;
    } catch (const InputError&) {
    }
  }
  return parsed;
}

// The message of the InputError that `parse` throws, or a note that it threw none.
template <typename Parse>
std::string input_error_message(Parse parse) {
  try {
    parse();
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no InputError)";
}

}  // namespace tava::test_support
