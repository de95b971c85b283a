#include "map/scalar_type.hpp"

#include <bit>
#include <cstdint>

#include "tava/io/number_text.hpp"

namespace tava {
namespace {

std::uint64_t unsigned_bits(std::string_view bytes, std::size_t size, ByteOrder order) {
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const std::size_t at = order == ByteOrder::kLittleEndian ? size - 1 - i : i;
    bits = (bits << 8U) | static_cast<unsigned char>(bytes[at]);
  }
  return bits;
}

std::int64_t sign_extended(std::uint64_t bits, std::size_t size) {
  if (size == 8) {
    return std::bit_cast<std::int64_t>(bits);
  }
  const std::uint64_t sign_bit = std::uint64_t{1} << (8 * size - 1);
  return static_cast<std::int64_t>(bits ^ sign_bit) - static_cast<std::int64_t>(sign_bit);
}

}  // namespace

bool is_supported(const ScalarType& type) {
  if (type.kind == ScalarKind::kFloat) {
    return type.size == 4 || type.size == 8;
  }
  return type.size == 1 || type.size == 2 || type.size == 4 || type.size == 8;
}

std::string describe(const ScalarType& type) {
  const char* prefix = type.kind == ScalarKind::kFloat    ? "float"
                       : type.kind == ScalarKind::kSigned ? "int"
                                                          : "uint";
  return prefix + std::to_string(8 * type.size);
}

double decode_scalar(std::string_view bytes, const ScalarType& type, ByteOrder order) {
  const std::uint64_t bits = unsigned_bits(bytes, type.size, order);
  switch (type.kind) {
    case ScalarKind::kFloat:
      return type.size == 4
                 ? static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(bits)))
                 : std::bit_cast<double>(bits);
    case ScalarKind::kSigned:
      return static_cast<double>(sign_extended(bits, type.size));
    case ScalarKind::kUnsigned:
      return static_cast<double>(bits);
  }
  return 0.0;
}

std::optional<double> parse_scalar_text(std::string_view token, const ScalarType& type) {
  const unsigned bits = static_cast<unsigned>(8 * type.size);
  switch (type.kind) {
    case ScalarKind::kFloat:
      return parse_real(token);
    case ScalarKind::kSigned: {
      const std::optional<std::int64_t> value = parse_signed(token);
      if (!value) {
        return std::nullopt;
      }
      if (bits < 64) {
        const std::int64_t limit = std::int64_t{1} << (bits - 1);
        if (*value < -limit || *value >= limit) {
          return std::nullopt;
        }
      }
      return static_cast<double>(*value);
    }
    case ScalarKind::kUnsigned: {
      const std::optional<std::uint64_t> value = parse_unsigned(token);
      if (!value || (bits < 64 && *value >= (std::uint64_t{1} << bits))) {
        return std::nullopt;
      }
      return static_cast<double>(*value);
    }
  }
  return std::nullopt;
}

}  // namespace tava
