#include "tava/io/line_reader.hpp"

#include <climits>
#include <utility>

#include "tava/core/error.hpp"

namespace tava {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && is_blank(text.front())) {
    text.remove_prefix(1);
  }
  while (!text.empty() && is_blank(text.back())) {
    text.remove_suffix(1);
  }
  return text;
}

}  // namespace

LineReader::LineReader(std::string_view bytes, std::string source, std::size_t max_line_bytes)
    : bytes_(bytes), source_(std::move(source)), max_line_bytes_(max_line_bytes) {}

std::optional<TextLine> LineReader::next() {
  if (offset_ >= bytes_.size()) {
    return std::nullopt;
  }
  // Saturates rather than overflows; no file that fits the readers' size caps gets there.
  const int number = line_number_ < INT_MAX ? line_number_ + 1 : INT_MAX;
  const std::string_view rest = bytes_.substr(offset_);
  const std::size_t break_at = rest.substr(0, max_line_bytes_ + 1).find('\n');
  std::string_view line;
  if (break_at != std::string_view::npos) {
    line = rest.substr(0, break_at);
  } else if (rest.size() <= max_line_bytes_) {
    line = rest;  // the last line, without a final line break
  } else {
    fail(number, "line is longer than " + std::to_string(max_line_bytes_) + " bytes");
  }
  if (const std::size_t nul = line.find('\0'); nul != std::string_view::npos) {
    fail(number, "NUL byte at column " + std::to_string(nul + 1) + " (binary data in a text line)");
  }
  offset_ += line.size() + (break_at != std::string_view::npos ? 1 : 0);
  line_number_ = number;
  return TextLine{trimmed(line), number};
}

std::optional<TextLine> LineReader::next_content(char comment_marker) {
  while (std::optional<TextLine> line = next()) {
    const bool is_comment =
        comment_marker != '\0' && !line->text.empty() && line->text.front() == comment_marker;
    if (!line->text.empty() && !is_comment) {
      return line;
    }
  }
  return std::nullopt;
}

void LineReader::fail(int line, const std::string& message) const {
  throw InputError(source_, line, message);
}

void require_text_room(const LineReader& reader, std::uint64_t records,
                       std::uint64_t values_per_record, int line, const std::string& what) {
  if (records == 0 || values_per_record == 0) {
    return;
  }
  const std::uint64_t available = reader.remaining_bytes();
  // The last value may lack its separator; the quotient form cannot overflow.
  const bool fits = records <= (available + 1) / (2 * values_per_record);
  if (!fits) {
    reader.fail(line, what + " need at least " + std::to_string(records) + " x " +
                          std::to_string(values_per_record) + " values, but only " +
                          std::to_string(available) + " bytes follow (truncated)");
  }
}

void split_words(std::string_view text, std::vector<std::string_view>& words) {
  words.clear();
  std::size_t position = 0;
  while (position < text.size()) {
    while (position < text.size() && is_blank(text[position])) {
      ++position;
    }
    const std::size_t start = position;
    while (position < text.size() && !is_blank(text[position])) {
      ++position;
    }
    if (position > start) {
      words.push_back(text.substr(start, position - start));
    }
  }
}

}  // namespace tava
