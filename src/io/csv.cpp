#include "tava/io/csv.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tava/core/error.hpp"
#include "tava/io/file_bytes.hpp"
#include "tava/io/line_reader.hpp"
#include "tava/io/number_text.hpp"

namespace tava {
namespace {

bool is_field_blank(char c) { return c == ' ' || c == '\t'; }

std::string_view trimmed_field(std::string_view text) {
  while (!text.empty() && is_field_blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_field_blank(text.back())) text.remove_suffix(1);
  return text;
}

// Splits one record into its fields, appending each field's unquoted text to `cells` and its
// end to `ends`. `name_of(k)` names field k in errors; `max_fields` stops a ragged row before
// it grows without bound. Returns the number of fields.
template <typename NameOf>
std::size_t split_record(const TextLine& line, const LineReader& reader, NameOf name_of,
                         std::size_t max_fields, std::string& cells,
                         std::vector<std::size_t>& ends) {
  const std::string_view text = line.text;
  std::size_t position = 0;
  std::size_t count = 0;
  while (true) {
    if (count == max_fields) {
      reader.fail(line.number, "row has more than " + std::to_string(max_fields) +
                                   " fields, the header has " + std::to_string(max_fields));
    }
    while (position < text.size() && is_field_blank(text[position])) ++position;
    if (position < text.size() && text[position] == '"') {
      ++position;
      while (true) {
        const std::size_t quote = text.find('"', position);
        if (quote == std::string_view::npos) {
          reader.fail(line.number, name_of(count) +
                                       ": unterminated quoted field (a quoted field may not "
                                       "span lines)");
        }
        cells.append(text.substr(position, quote - position));
        position = quote + 1;
        if (position < text.size() && text[position] == '"') {  // "" is one quote
          cells += '"';
          ++position;
          continue;
        }
        break;
      }
      while (position < text.size() && is_field_blank(text[position])) ++position;
      if (position < text.size() && text[position] != ',') {
        reader.fail(line.number, name_of(count) + ": text after the closing quote");
      }
    } else {
      const std::size_t comma = std::min(text.find(',', position), text.size());
      const std::string_view field = trimmed_field(text.substr(position, comma - position));
      if (field.find('"') != std::string_view::npos) {
        reader.fail(line.number, name_of(count) + ": '\"' inside an unquoted field " +
                                     quoted(field) + " (quote the whole field)");
      }
      cells.append(field);
      position = comma;
    }
    ends.push_back(cells.size());
    ++count;
    if (position >= text.size()) return count;
    ++position;  // the comma; a comma at the end of the line starts one more, empty field
  }
}

}  // namespace

std::optional<std::size_t> CsvTable::find_column(std::string_view name) const {
  for (std::size_t index = 0; index < header_.size(); ++index) {
    if (header_[index] == name) return index;
  }
  return std::nullopt;
}

std::size_t CsvTable::column(std::string_view name) const {
  if (const std::optional<std::size_t> index = find_column(name)) return *index;
  std::string present;
  for (const std::string& column_name : header_) {
    present += (present.empty() ? "" : ", ") + column_name;
  }
  throw InputError(source_, header_line_,
                   "missing column " + quoted(name) + "; the header has: " + present);
}

std::string_view CsvTable::text(std::size_t row, std::size_t column) const {
  const std::size_t cell = row * header_.size() + column;
  if (row >= row_count() || column >= header_.size()) {
    throw std::out_of_range("CsvTable::text: no cell (" + std::to_string(row) + ", " +
                            std::to_string(column) + ")");
  }
  return std::string_view(cells_).substr(cell_starts_[cell],
                                         cell_starts_[cell + 1] - cell_starts_[cell]);
}

double CsvTable::number(std::size_t row, std::size_t column) const {
  const std::string_view cell = text(row, column);
  const std::optional<double> value = parse_real(cell);
  if (!value) fail(row, column, "not a number: " + quoted(cell));
  if (!std::isfinite(*value)) fail(row, column, "not a finite number: " + quoted(cell));
  return *value;
}

std::int64_t CsvTable::integer(std::size_t row, std::size_t column) const {
  const std::string_view cell = text(row, column);
  const std::optional<std::int64_t> value = parse_signed(cell);
  if (!value) fail(row, column, "not an integer: " + quoted(cell));
  return *value;
}

void CsvTable::fail(std::size_t row, std::size_t column, const std::string& message) const {
  throw InputError(source_, line(row), "column " + quoted(header_.at(column)) + ": " + message);
}

void CsvTable::fail_row(std::size_t row, const std::string& message) const {
  throw InputError(source_, line(row), message);
}

CsvTable parse_csv(std::string_view text, const std::string& source) {
  // Spreadsheets often start UTF-8 CSV with a byte-order mark; it is not part of the header.
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
  if (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) {
    text.remove_prefix(kByteOrderMark.size());
  }
  CsvTable table;
  table.source_ = source;
  LineReader reader(text, source);
  const std::optional<TextLine> header_line = reader.next_content('#');
  if (!header_line) {
    reader.fail(1, "empty file: no header row");
  }
  table.header_line_ = header_line->number;

  std::vector<std::size_t> header_ends;
  std::string header_text;
  const auto header_field = [](std::size_t k) { return "header field " + std::to_string(k + 1); };
  const std::size_t column_count =
      split_record(*header_line, reader, header_field, kMaxTextLineBytes, header_text, header_ends);
  std::size_t start = 0;
  for (std::size_t k = 0; k < column_count; ++k) {
    std::string name = header_text.substr(start, header_ends[k] - start);
    start = header_ends[k];
    if (name.empty()) {
      reader.fail(header_line->number, header_field(k) + " is empty: every column needs a name");
    }
    if (table.find_column(name)) {
      reader.fail(header_line->number, "column " + quoted(name) + " appears twice in the header");
    }
    table.header_.push_back(std::move(name));
  }

  const auto column_name = [&table](std::size_t k) {
    return k < table.header_.size() ? "column " + quoted(table.header_[k])
                                    : "field " + std::to_string(k + 1);
  };
  while (const std::optional<TextLine> line = reader.next_content()) {
    const std::size_t fields =
        split_record(*line, reader, column_name, column_count, table.cells_, table.cell_starts_);
    if (fields != column_count) {
      reader.fail(line->number, "row has " + std::to_string(fields) + " field" +
                                    (fields == 1 ? "" : "s") + ", the header has " +
                                    std::to_string(column_count));
    }
    table.row_lines_.push_back(line->number);
  }
  return table;
}

CsvTable read_csv(const std::string& path, std::size_t max_bytes) {
  const std::string bytes = read_file_bytes(path, max_bytes);
  return parse_csv(bytes, path);
}

std::string csv_field(std::string_view text) {
  // An empty field is quoted too, so a one-column row of it is not a skipped blank line.
  const bool needs_quotes = text.empty() || text.find_first_of(",\"") != std::string_view::npos ||
                            is_field_blank(text.front()) || is_field_blank(text.back());
  if (!needs_quotes) return std::string(text);
  std::string field = "\"";
  for (const char c : text) {
    field += c;
    if (c == '"') field += '"';
  }
  return field + '"';
}

}  // namespace tava
