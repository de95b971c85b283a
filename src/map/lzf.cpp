#include "map/lzf.hpp"

namespace tava {
namespace {

[[noreturn]] void fail_at(std::size_t offset, const std::string& what) {
  throw LzfError(offset, what);
}

}  // namespace

// The format: a control byte c. When c < 32, c + 1 literal bytes follow. Otherwise the top
// three bits give a length (7 means "add the next byte"), the low five bits and the following
// byte a distance: copy length + 2 bytes from distance + 1 bytes back in the output, which may
// overlap what is being written (a run).
std::string lzf_decompress(std::string_view compressed, std::size_t decompressed_size) {
  std::string output;
  output.reserve(decompressed_size);
  std::size_t in = 0;
  while (in < compressed.size()) {
    const std::size_t control_at = in;
    const auto control = static_cast<unsigned char>(compressed[in++]);
    if (control < 32) {
      const std::size_t length = control + 1U;
      if (length > compressed.size() - in) {
        fail_at(control_at, "literal run of " + std::to_string(length) + " bytes is truncated");
      }
      if (length > decompressed_size - output.size()) {
        fail_at(control_at, "expands past the " + std::to_string(decompressed_size) +
                                " bytes the header promises");
      }
      output.append(compressed.substr(in, length));
      in += length;
      continue;
    }
    std::size_t length = control >> 5U;
    const std::size_t extra_bytes = length == 7 ? 2 : 1;
    if (extra_bytes > compressed.size() - in) {
      fail_at(control_at, "back reference is truncated");
    }
    if (length == 7) {
      length += static_cast<unsigned char>(compressed[in++]);
    }
    length += 2;
    const std::size_t distance =
        ((std::size_t{control} & 0x1FU) << 8U) + static_cast<unsigned char>(compressed[in++]) + 1;
    if (distance > output.size()) {
      fail_at(control_at, "back reference reaches " + std::to_string(distance) +
                              " bytes back, before the start of the output");
    }
    if (length > decompressed_size - output.size()) {
      fail_at(control_at, "expands past the " + std::to_string(decompressed_size) +
                              " bytes the header promises");
    }
    // Byte by byte: a reference may overlap the bytes it produces.
    std::size_t from = output.size() - distance;
    for (std::size_t i = 0; i < length; ++i) {
      output.push_back(output[from++]);
    }
  }
  if (output.size() != decompressed_size) {
    fail_at(compressed.size(), "expands to " + std::to_string(output.size()) + " bytes, not the " +
                                   std::to_string(decompressed_size) + " the header promises");
  }
  return output;
}

}  // namespace tava
