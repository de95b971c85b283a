// Strict, locale-independent parsing of numbers in text files, for every reader.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace tava {

// A decimal real ("1", "-2.5e3", "nan", "inf"); nothing when the text holds anything else,
// trailing garbage included, or the value is out of double's range. One leading '+' is allowed.
std::optional<double> parse_real(std::string_view text);

// Decimal integers with the same rules; nothing on overflow.
std::optional<std::int64_t> parse_signed(std::string_view text);
std::optional<std::uint64_t> parse_unsigned(std::string_view text);

// The text in quotes for an error message: cut to a readable length, unprintable bytes escaped,
// so hostile input never floods or garbles a terminal.
std::string quoted(std::string_view text);

}  // namespace tava
