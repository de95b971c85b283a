// LZF decompression (Marc Lehmann's liblzf format), the codec of PCD's binary_compressed data.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace tava {

// A damaged LZF stream: what() says what is wrong, offset() where in the compressed bytes.
class LzfError : public std::runtime_error {
 public:
  LzfError(std::size_t offset, const std::string& what)
      : std::runtime_error(what), offset_(offset) {}
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

// The most bytes one compressed byte can stand for: a 3-byte back reference copies 264 bytes.
inline constexpr std::size_t kLzfMaxExpansion = 88;

// Decompresses `compressed`, which must expand to exactly `decompressed_size` bytes. Throws
// LzfError on a stream that is truncated, refers before the start of the output, or expands to
// any other size. The caller bounds decompressed_size (see kLzfMaxExpansion) before calling.
std::string lzf_decompress(std::string_view compressed, std::size_t decompressed_size);

}  // namespace tava
