#include "map/pcd_reader.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <unordered_set>

#include "map/lzf.hpp"
#include "map/scalar_type.hpp"
#include "tava/core/error.hpp"
#include "tava/io/line_reader.hpp"
#include "tava/io/number_text.hpp"

namespace tava {
namespace {

// Caps that keep a hostile header from making the reader allocate or loop without bound. Real
// clouds sit far below them (PCL's largest descriptors have a few hundred values per point).
constexpr std::size_t kMaxFields = 4096;
constexpr std::uint64_t kMaxValuesPerField = std::uint64_t{1} << 20;
constexpr std::uint64_t kMaxPointBytes = std::uint64_t{1} << 20;
constexpr std::uint64_t kMaxPoints = std::uint64_t{1} << 32;

enum class Key { kVersion, kFields, kSize, kType, kCount, kWidth, kHeight, kViewpoint, kPoints };
constexpr std::size_t kKeyCount = 9;
constexpr std::array<const char*, kKeyCount> kKeyNames = {
    "VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS"};

std::optional<Key> key_named(std::string_view word) {
  if (word == "COLUMNS") {
    return Key::kFields;  // the name of FIELDS before version 0.7
  }
  for (std::size_t i = 0; i < kKeyCount; ++i) {
    if (word == kKeyNames[i]) {
      return static_cast<Key>(i);
    }
  }
  return std::nullopt;
}

// One header line: where it was and the words after its key.
struct HeaderEntry {
  int line = 0;  // 0 when the header lacks the key
  std::vector<std::string_view> values;
};

enum class Encoding { kAscii, kBinary, kBinaryCompressed };

struct Field {
  std::string_view name;
  ScalarType type;
  std::uint64_t count = 1;
  std::uint64_t bytes() const { return type.size * count; }
  // PCL's padding: present in binary rows, absent from binary_compressed columns.
  bool is_padding() const { return name == "_"; }
};

struct Header {
  std::vector<Field> fields;
  std::array<std::size_t, 3> xyz_fields{};  // indices of x, y, z in `fields`
  std::uint64_t points = 0;
  Encoding encoding = Encoding::kAscii;
  int data_line = 0;
  std::size_t data_offset = 0;  // first byte after the DATA line
};

// Reads the lines up to and including DATA, keeping each key's words.
class HeaderReader {
 public:
  explicit HeaderReader(LineReader& reader) : reader_(reader) {}

  Header read() {
    std::vector<std::string_view> words;
    while (const std::optional<TextLine> line = reader_.next_content('#')) {
      split_words(line->text, words);
      if (words.front() == "DATA") {
        return interpret(*line, words);
      }
      const std::optional<Key> key = key_named(words.front());
      if (!key) {
        reader_.fail(line->number, "unknown header key " + quoted(words.front()));
      }
      HeaderEntry& entry = entries_[static_cast<std::size_t>(*key)];
      if (entry.line != 0) {
        reader_.fail(line->number, std::string(name(*key)) + " appears twice (first on line " +
                                       std::to_string(entry.line) + ")");
      }
      entry.line = line->number;
      entry.values.assign(words.begin() + 1, words.end());
    }
    reader_.fail(reader_.last_line_number(), "the header ends without a DATA line");
  }

 private:
  const HeaderEntry& entry(Key key) const { return entries_[static_cast<std::size_t>(key)]; }
  static const char* name(Key key) { return kKeyNames[static_cast<std::size_t>(key)]; }

  Header interpret(const TextLine& data_line, const std::vector<std::string_view>& words) {
    Header header;
    header.data_line = data_line.number;
    header.data_offset = reader_.offset();
    header.encoding = encoding(data_line, words);
    check_version();
    header.fields = fields(data_line.number);
    header.xyz_fields = xyz_fields(header.fields);
    check_point_bytes(header.fields);
    header.points = point_count(data_line.number);
    check_viewpoint();
    return header;
  }

  Encoding encoding(const TextLine& line, const std::vector<std::string_view>& words) const {
    if (words.size() == 2 && words[1] == "ascii") {
      return Encoding::kAscii;
    }
    if (words.size() == 2 && words[1] == "binary") {
      return Encoding::kBinary;
    }
    if (words.size() == 2 && words[1] == "binary_compressed") {
      return Encoding::kBinaryCompressed;
    }
    reader_.fail(line.number, "DATA must be ascii, binary or binary_compressed");
  }

  std::string_view single_value(Key key) const {
    const HeaderEntry& found = entry(key);
    if (found.values.size() != 1) {
      reader_.fail(found.line, std::string(name(key)) + " takes one value, not " +
                                   std::to_string(found.values.size()));
    }
    return found.values.front();
  }

  void check_version() const {
    if (entry(Key::kVersion).line == 0) {
      return;  // optional before 0.7
    }
    static constexpr std::array<std::string_view, 6> kKnown = {"0.7", ".7",  "0.6",
                                                               ".6",  "0.5", ".5"};
    const std::string_view version = single_value(Key::kVersion);
    for (const std::string_view known : kKnown) {
      if (version == known) {
        return;
      }
    }
    reader_.fail(entry(Key::kVersion).line,
                 "unsupported VERSION " + quoted(version) + " (expected 0.5, 0.6 or 0.7)");
  }

  // The entry of a per-field key, which must hold one value per field.
  const HeaderEntry& per_field(Key key, std::size_t field_count, int data_line) const {
    const HeaderEntry& found = entry(key);
    if (found.line == 0) {
      reader_.fail(data_line, std::string("the header has no ") + name(key) + " line");
    }
    if (found.values.size() != field_count) {
      reader_.fail(found.line, std::string(name(key)) + " has " +
                                   std::to_string(found.values.size()) + " values for " +
                                   std::to_string(field_count) + " FIELDS");
    }
    return found;
  }

  // The type that a field's TYPE letter and SIZE give it.
  ScalarType field_type(std::string_view field, std::string_view type, std::string_view size,
                        int type_line, int size_line) const {
    if (type != "F" && type != "I" && type != "U") {
      reader_.fail(type_line,
                   "field " + quoted(field) + ": TYPE " + quoted(type) + " is not I, U or F");
    }
    const ScalarKind kind = type == "F"   ? ScalarKind::kFloat
                            : type == "I" ? ScalarKind::kSigned
                                          : ScalarKind::kUnsigned;
    const std::optional<std::uint64_t> bytes = parse_unsigned(size);
    const ScalarType result{kind, bytes && *bytes <= 8 ? static_cast<std::size_t>(*bytes) : 0};
    if (!is_supported(result)) {
      reader_.fail(size_line, "field " + quoted(field) + ": SIZE " + quoted(size) +
                                  " does not fit TYPE " + std::string(type) +
                                  (kind == ScalarKind::kFloat ? " (4 or 8)" : " (1, 2, 4 or 8)"));
    }
    return result;
  }

  std::uint64_t values_per_point(std::string_view field, std::string_view count, int line) const {
    const std::optional<std::uint64_t> values = parse_unsigned(count);
    if (!values || *values == 0 || *values > kMaxValuesPerField) {
      reader_.fail(line, "field " + quoted(field) + ": COUNT " + quoted(count) +
                             " is not a whole number from 1 to " +
                             std::to_string(kMaxValuesPerField));
    }
    return *values;
  }

  std::vector<Field> fields(int data_line) const {
    const HeaderEntry& names = entry(Key::kFields);
    if (names.line == 0) {
      reader_.fail(data_line, "the header has no FIELDS line");
    }
    if (names.values.empty() || names.values.size() > kMaxFields) {
      reader_.fail(names.line, "FIELDS must name 1 to " + std::to_string(kMaxFields) +
                                   " fields, not " + std::to_string(names.values.size()));
    }
    const std::size_t count = names.values.size();
    const HeaderEntry& sizes = per_field(Key::kSize, count, data_line);
    const HeaderEntry& types = per_field(Key::kType, count, data_line);
    // COUNT defaults to 1 before version 0.7.
    const HeaderEntry* counts =
        entry(Key::kCount).line != 0 ? &per_field(Key::kCount, count, data_line) : nullptr;
    std::unordered_set<std::string_view> seen;
    std::vector<Field> result(count);
    for (std::size_t i = 0; i < count; ++i) {
      Field& field = result[i];
      field.name = names.values[i];
      if (!field.is_padding() && !seen.insert(field.name).second) {
        reader_.fail(names.line, "field " + quoted(field.name) + " appears twice");
      }
      field.type = field_type(field.name, types.values[i], sizes.values[i], types.line, sizes.line);
      if (counts != nullptr) {
        field.count = values_per_point(field.name, counts->values[i], counts->line);
      }
    }
    return result;
  }

  std::array<std::size_t, 3> xyz_fields(const std::vector<Field>& fields) const {
    static constexpr std::array<std::string_view, 3> kAxes = {"x", "y", "z"};
    std::array<std::size_t, 3> indices{};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      std::size_t i = 0;
      while (i < fields.size() && fields[i].name != kAxes[axis]) {
        ++i;
      }
      if (i == fields.size()) {
        reader_.fail(entry(Key::kFields).line,
                     "FIELDS has no " + quoted(kAxes[axis]) + " (x, y and z are required)");
      }
      if (fields[i].type.kind != ScalarKind::kFloat) {
        reader_.fail(entry(Key::kType).line,
                     "field " + quoted(kAxes[axis]) + " must be TYPE F (floating point)");
      }
      if (fields[i].count != 1) {
        reader_.fail(entry(Key::kCount).line,
                     "field " + quoted(kAxes[axis]) + " must have COUNT 1");
      }
      indices[axis] = i;
    }
    return indices;
  }

  void check_point_bytes(const std::vector<Field>& fields) const {
    std::uint64_t total = 0;  // each field is at most 8 * 2^20 bytes: no overflow
    for (const Field& field : fields) {
      total += field.bytes();
    }
    if (total > kMaxPointBytes) {
      const Key key = entry(Key::kCount).line != 0 ? Key::kCount : Key::kSize;
      reader_.fail(entry(key).line, "a point of " + std::to_string(total) +
                                        " bytes is more than the " +
                                        std::to_string(kMaxPointBytes) + " this reader accepts");
    }
  }

  std::optional<std::uint64_t> optional_count(Key key) const {
    if (entry(key).line == 0) {
      return std::nullopt;
    }
    const std::string_view text = single_value(key);
    const std::optional<std::uint64_t> value = parse_unsigned(text);
    if (!value) {
      reader_.fail(entry(key).line,
                   std::string(name(key)) + " " + quoted(text) + " is not a whole number");
    }
    if (*value > kMaxPoints) {
      reader_.fail(entry(key).line, std::string(name(key)) + " " + std::to_string(*value) +
                                        " is more than the " + std::to_string(kMaxPoints) +
                                        " points this reader accepts");
    }
    return value;
  }

  // POINTS must equal WIDTH x HEIGHT; files before 0.7 may give only one side of that.
  std::uint64_t point_count(int data_line) const {
    const std::optional<std::uint64_t> points = optional_count(Key::kPoints);
    const std::optional<std::uint64_t> width = optional_count(Key::kWidth);
    const std::optional<std::uint64_t> height = optional_count(Key::kHeight);
    if (!points && !width) {
      reader_.fail(data_line, "the header has no POINTS (or WIDTH) line");
    }
    if (height && !width) {
      reader_.fail(entry(Key::kHeight).line, "HEIGHT without WIDTH");
    }
    if (!width) {
      return *points;
    }
    const std::uint64_t product = *width * height.value_or(1);  // each at most 2^32
    if (points && *points != product) {
      reader_.fail(entry(Key::kPoints).line,
                   "POINTS " + std::to_string(*points) + " is not WIDTH x HEIGHT = " +
                       std::to_string(*width) + " x " + std::to_string(height.value_or(1)));
    }
    if (product > kMaxPoints) {
      reader_.fail(entry(Key::kWidth).line, "WIDTH x HEIGHT = " + std::to_string(product) +
                                                " is more than the " + std::to_string(kMaxPoints) +
                                                " points this reader accepts");
    }
    return product;
  }

  void check_viewpoint() const {
    const HeaderEntry& viewpoint = entry(Key::kViewpoint);
    if (viewpoint.line == 0) {
      return;
    }
    if (viewpoint.values.size() != 7) {
      reader_.fail(viewpoint.line, "VIEWPOINT takes 7 numbers (tx ty tz qw qx qy qz), not " +
                                       std::to_string(viewpoint.values.size()));
    }
    for (const std::string_view value : viewpoint.values) {
      const std::optional<double> number = parse_real(value);
      if (!number || !std::isfinite(*number)) {
        reader_.fail(viewpoint.line, "VIEWPOINT value " + quoted(value) + " is not a number");
      }
    }
  }

  LineReader& reader_;
  std::array<HeaderEntry, kKeyCount> entries_;
};

std::string point_label(std::uint64_t index, std::uint64_t total) {
  return "point " + std::to_string(index + 1) + " of " + std::to_string(total);
}

std::vector<Vec3> read_ascii(LineReader& reader, const Header& header) {
  std::uint64_t values_per_point = 0;
  for (const Field& field : header.fields) {
    values_per_point += field.count;
  }
  require_text_room(reader, header.points, values_per_point, header.data_line,
                    "DATA ascii: " + std::to_string(header.points) + " points");
  std::vector<Vec3> points;
  points.reserve(header.points);
  std::vector<std::string_view> words;
  std::uint64_t index = 0;
  while (const std::optional<TextLine> line = reader.next_content()) {
    if (index == header.points) {
      reader.fail(line->number, "data after the " + std::to_string(header.points) +
                                    " points the header announces");
    }
    split_words(line->text, words);
    if (words.size() != values_per_point) {
      reader.fail(line->number, point_label(index, header.points) + ": expected " +
                                    std::to_string(values_per_point) + " values, found " +
                                    std::to_string(words.size()));
    }
    Vec3 point = Vec3::Zero();
    std::size_t word = 0;
    for (std::size_t f = 0; f < header.fields.size(); ++f) {
      const Field& field = header.fields[f];
      for (std::uint64_t value_index = 0; value_index < field.count; ++value_index, ++word) {
        const std::optional<double> value = parse_scalar_text(words[word], field.type);
        if (!value) {
          reader.fail(line->number, point_label(index, header.points) + ", field " +
                                        quoted(field.name) + ": " + quoted(words[word]) +
                                        " is not a " + describe(field.type));
        }
        for (std::size_t axis = 0; axis < 3; ++axis) {
          if (header.xyz_fields[axis] == f) {
            point[axis] = *value;  // x, y and z have COUNT 1
          }
        }
      }
    }
    if (point.allFinite()) {
      points.push_back(point);
    }
    ++index;
  }
  if (index < header.points) {
    reader.fail(header.data_line, "DATA ascii: expected " + std::to_string(header.points) +
                                      " points, found " + std::to_string(index) + " (truncated)");
  }
  return points;
}

// Where each point's x, y and z lie in a block of point data, and how they are stored.
struct CoordinateLayout {
  std::array<std::uint64_t, 3> first{};   // byte of point 0's coordinate
  std::array<std::uint64_t, 3> stride{};  // bytes from one point's coordinate to the next
  std::array<ScalarType, 3> type{};
};

std::vector<Vec3> decode_points(std::string_view data, const CoordinateLayout& layout,
                                std::uint64_t count) {
  std::vector<Vec3> points;
  points.reserve(count);  // the caller has checked that `data` holds them all
  for (std::uint64_t i = 0; i < count; ++i) {
    Vec3 point;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const std::uint64_t at = layout.first[axis] + i * layout.stride[axis];
      point[axis] = decode_scalar(data.substr(at, layout.type[axis].size), layout.type[axis],
                                  ByteOrder::kLittleEndian);
    }
    if (point.allFinite()) {
      points.push_back(point);
    }
  }
  return points;
}

// Rows of whole points, padding included: x0 y0 z0 ... x1 y1 z1 ...
std::vector<Vec3> read_binary(std::string_view bytes, const Header& header, LineReader& reader) {
  std::uint64_t point_bytes = 0;
  CoordinateLayout layout;
  for (std::size_t f = 0; f < header.fields.size(); ++f) {
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (header.xyz_fields[axis] == f) {
        layout.first[axis] = point_bytes;
        layout.type[axis] = header.fields[f].type;
      }
    }
    point_bytes += header.fields[f].bytes();
  }
  layout.stride.fill(point_bytes);
  const std::uint64_t expected = header.points * point_bytes;
  const std::uint64_t found = bytes.size() - header.data_offset;
  if (found != expected) {
    reader.fail(header.data_line,
                "DATA binary: expected " + std::to_string(expected) + " bytes of point data (" +
                    std::to_string(header.points) + " points of " + std::to_string(point_bytes) +
                    " bytes), found " + std::to_string(found) +
                    (found < expected ? " (truncated)" : " (extra bytes at the end)"));
  }
  return decode_points(bytes.substr(header.data_offset), layout, header.points);
}

std::uint32_t little_endian_u32(std::string_view bytes) {
  return static_cast<std::uint32_t>(
      decode_scalar(bytes, {ScalarKind::kUnsigned, 4}, ByteOrder::kLittleEndian));
}

// Two little-endian uint32 (compressed and decompressed size), then LZF data that expands to
// columns of single fields, padding left out: x0 x1 ... y0 y1 ... z0 z1 ...
std::vector<Vec3> read_binary_compressed(std::string_view bytes, const Header& header,
                                         LineReader& reader) {
  const auto fail = [&](const std::string& message) {
    reader.fail(header.data_line, "DATA binary_compressed: " + message);
  };
  const std::string_view data = bytes.substr(header.data_offset);
  if (header.points == 0 && data.empty()) {
    return {};
  }
  if (data.size() < 8) {
    fail("expected an 8-byte size block, found " + std::to_string(data.size()) +
         " bytes (truncated)");
  }
  const std::uint64_t compressed_size = little_endian_u32(data.substr(0, 4));
  const std::uint64_t decompressed_size = little_endian_u32(data.substr(4, 4));
  CoordinateLayout layout;
  std::uint64_t column_start = 0;
  for (std::size_t f = 0; f < header.fields.size(); ++f) {
    const Field& field = header.fields[f];
    if (field.is_padding()) {
      continue;
    }
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (header.xyz_fields[axis] == f) {
        layout.first[axis] = column_start;
        layout.stride[axis] = field.type.size;
        layout.type[axis] = field.type;
      }
    }
    column_start += field.bytes() * header.points;
  }
  if (decompressed_size != column_start) {
    fail("the size block promises " + std::to_string(decompressed_size) +
         " bytes of point data, but " + std::to_string(header.points) + " points need " +
         std::to_string(column_start));
  }
  if (compressed_size != data.size() - 8) {
    fail("the size block promises " + std::to_string(compressed_size) +
         " bytes of compressed data, found " + std::to_string(data.size() - 8) +
         (compressed_size > data.size() - 8 ? " (truncated)" : " (extra bytes at the end)"));
  }
  if (decompressed_size > compressed_size * kLzfMaxExpansion) {
    fail(std::to_string(compressed_size) + " bytes of LZF data cannot expand to " +
         std::to_string(decompressed_size));
  }
  std::string columns;
  try {
    columns = lzf_decompress(data.substr(8), decompressed_size);
  } catch (const LzfError& error) {
    fail("damaged LZF data at byte offset " +
         std::to_string(header.data_offset + 8 + error.offset()) + ": " + error.what());
  }
  return decode_points(columns, layout, header.points);
}

}  // namespace

std::vector<Vec3> parse_pcd(std::string_view bytes, const std::string& source) {
  if (bytes.empty()) {
    throw InputError(source, "empty file");
  }
  LineReader reader(bytes, source);
  const Header header = HeaderReader(reader).read();
  switch (header.encoding) {
    case Encoding::kAscii:
      return read_ascii(reader, header);
    case Encoding::kBinary:
      return read_binary(bytes, header, reader);
    case Encoding::kBinaryCompressed:
      return read_binary_compressed(bytes, header, reader);
  }
  return {};
}

}  // namespace tava
