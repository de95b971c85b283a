// The scalar types of point-cloud files (PCD's TYPE/SIZE pairs, PLY's property types) and how
// to read one value of each from binary data or from an ASCII token.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace tava {

enum class ScalarKind { kSigned, kUnsigned, kFloat };
enum class ByteOrder { kLittleEndian, kBigEndian };

struct ScalarType {
  ScalarKind kind = ScalarKind::kFloat;
  std::size_t size = 4;  // bytes: 1, 2, 4 or 8 (floats: 4 or 8)

  bool operator==(const ScalarType&) const = default;
};

// Whether the pair names a real type: integers of 1, 2, 4 or 8 bytes, floats of 4 or 8.
bool is_supported(const ScalarType& type);

// "int16", "float32", ... for messages.
std::string describe(const ScalarType& type);

// The value held in the first type.size bytes of `bytes` (the caller checks there are that
// many). Integers of 8 bytes lose precision above 2^53; the readers use those only to skip.
double decode_scalar(std::string_view bytes, const ScalarType& type, ByteOrder order);

// The value of an ASCII token of this type: a real for floats (nan and inf allowed), an
// integer in the type's range otherwise; nothing when the token is not one.
std::optional<double> parse_scalar_text(std::string_view token, const ScalarType& type);

}  // namespace tava
