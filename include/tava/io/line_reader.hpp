// Line-by-line reading of a text header (or text data) with line numbers, for every
// reader, so each reports "file:line: what is wrong" the same way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tava {

// No header or ASCII data line of a map file is anywhere near this long; a longer one means
// the file is not what its name says.
inline constexpr std::size_t kMaxTextLineBytes = std::size_t{1} << 20;

struct TextLine {
  std::string_view text;  // without the line break (and a '\r' before it), ends trimmed
  int number = 0;         // 1-based
};

class LineReader {
 public:
  // `bytes` must outlive the reader; `source` names them in errors.
  LineReader(std::string_view bytes, std::string source,
             std::size_t max_line_bytes = kMaxTextLineBytes);

  // The next line, or nothing at the end of the bytes. Throws InputError on a line longer than
  // the limit or one holding a NUL byte (text files have none).
  std::optional<TextLine> next();
  // The next line that is neither blank nor, when `comment_marker` is set, a comment.
  std::optional<TextLine> next_content(char comment_marker = '\0');

  // Where the unread bytes begin: the first byte of binary data once the header is read.
  std::size_t offset() const { return offset_; }
  std::size_t remaining_bytes() const { return bytes_.size() - offset_; }
  int last_line_number() const { return line_number_; }
  const std::string& source() const { return source_; }

  // Throws InputError "source:line: message".
  [[noreturn]] void fail(int line, const std::string& message) const;

 private:
  std::string_view bytes_;
  std::string source_;
  std::size_t max_line_bytes_;
  std::size_t offset_ = 0;
  int line_number_ = 0;
};

// Fails at `line` unless the unread text could hold `records` more lines of at least
// `values_per_record` values (each value takes a character and a separator), so that a hostile
// count is refused before anything is reserved for it. `what` starts the message.
void require_text_room(const LineReader& reader, std::uint64_t records,
                       std::uint64_t values_per_record, int line, const std::string& what);

// Splits a line into words at spaces and tabs; `words` is cleared first and reused, so a
// reader's loop over many data lines does not allocate per line.
void split_words(std::string_view text, std::vector<std::string_view>& words);

}  // namespace tava
