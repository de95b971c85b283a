// Comma-separated tables with a header row (study data, `tava cluster` samples), read strictly:
// every cell keeps the line it came from, so each error reads "file:line: column 'x': what".
//
// The dialect (RFC 4180 basics, documented in docs/formats.md):
// - The first record is the header: unique, non-empty column names.
// - Lines starting with '#' before the header are comments (a provenance note); after the
//   header every non-blank line is a record. Blank lines are skipped anywhere.
// - Fields are separated by commas; spaces and tabs around a field are dropped. A field may be
//   double-quoted, to hold commas or spaces; "" inside quotes is one quote. A quoted field may
//   not span lines, and a quote inside an unquoted field is an error.
// - Every record has as many fields as the header. Line ends may be LF or CRLF.
// - NUL bytes, lines over kMaxTextLineBytes and files over the byte cap are refused.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tava {

// Far above any study or sample table; a larger file is refused before it is loaded.
inline constexpr std::size_t kDefaultMaxCsvBytes = std::size_t{64} << 20;

class CsvTable {
 public:
  // The file (or text) the table came from, as errors name it.
  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }
  int header_line() const { return header_line_; }
  std::size_t row_count() const { return row_lines_.size(); }
  std::size_t column_count() const { return header_.size(); }
  // The 1-based source line of a data row (rows are 0-based).
  int line(std::size_t row) const { return row_lines_.at(row); }

  // The index of the named column (exact, case-sensitive match), or nothing.
  std::optional<std::size_t> find_column(std::string_view name) const;
  // The same, but a missing column is an InputError at the header line that names the column
  // and lists the ones present.
  std::size_t column(std::string_view name) const;

  // The cell's text, unquoted; valid while the table lives.
  std::string_view text(std::size_t row, std::size_t column) const;
  // A finite decimal real (parse_real's rules); otherwise an InputError at the row's line:
  // "column 'time_s': not a number: 'abc'" ("not a finite number" for nan and inf).
  double number(std::size_t row, std::size_t column) const;
  // A whole decimal number (parse_signed's rules); otherwise an InputError, as number().
  std::int64_t integer(std::size_t row, std::size_t column) const;

  // Throws InputError "source:line: column 'name': message" for a cell...
  [[noreturn]] void fail(std::size_t row, std::size_t column, const std::string& message) const;
  // ... and "source:line: message" for a whole row.
  [[noreturn]] void fail_row(std::size_t row, const std::string& message) const;

 private:
  friend CsvTable parse_csv(std::string_view text, const std::string& source);

  std::string source_;
  std::vector<std::string> header_;
  int header_line_ = 0;
  std::vector<int> row_lines_;
  // Every cell's unquoted text back to back, row-major; cell k spans
  // [cell_starts_[k], cell_starts_[k + 1]). One buffer instead of a string per cell keeps a
  // large table compact.
  std::string cells_;
  std::vector<std::size_t> cell_starts_{0};
};

// Parses CSV text; `source` names it in errors. Throws InputError on an empty text (no
// header), a malformed field or a ragged row. A header without rows is a valid, empty table.
CsvTable parse_csv(std::string_view text, const std::string& source);

// Reads and parses a CSV file, refusing one larger than `max_bytes`.
CsvTable read_csv(const std::string& path, std::size_t max_bytes = kDefaultMaxCsvBytes);

// The text as one CSV field for writers: quoted (quotes doubled) when it is empty or holds a
// comma, a quote, or spaces at either end, which the reader would otherwise split or drop.
std::string csv_field(std::string_view text);

}  // namespace tava
