#include "map/ply_reader.hpp"

#include <array>
#include <cstdint>
#include <optional>

#include "map/scalar_type.hpp"
#include "tava/core/error.hpp"
#include "tava/io/line_reader.hpp"
#include "tava/io/number_text.hpp"

namespace tava {
namespace {

// Caps that keep a hostile header from making the reader allocate or loop without bound.
constexpr std::size_t kMaxElements = 256;
constexpr std::size_t kMaxProperties = 4096;  // per element
constexpr std::uint64_t kMaxInstances = std::uint64_t{1} << 32;

enum class Format { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

struct Property {
  std::string_view name;
  ScalarType type;                            // the value's, or each list item's
  std::optional<ScalarType> list_count_type;  // set for a list property
  int line = 0;
};

struct Element {
  std::string_view name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  int line = 0;
};

struct Header {
  Format format = Format::kAscii;
  std::vector<Element> elements;
  std::size_t vertex_element = 0;
  std::array<std::size_t, 3> xyz_properties{};  // indices into the vertex's properties
  int end_line = 0;
  std::size_t data_offset = 0;  // first byte after end_header
};

std::optional<ScalarType> scalar_named(std::string_view name) {
  struct Named {
    std::string_view name;
    ScalarType type;
  };
  static constexpr std::array<Named, 16> kTypes = {{
      {"char", {ScalarKind::kSigned, 1}},
      {"int8", {ScalarKind::kSigned, 1}},
      {"uchar", {ScalarKind::kUnsigned, 1}},
      {"uint8", {ScalarKind::kUnsigned, 1}},
      {"short", {ScalarKind::kSigned, 2}},
      {"int16", {ScalarKind::kSigned, 2}},
      {"ushort", {ScalarKind::kUnsigned, 2}},
      {"uint16", {ScalarKind::kUnsigned, 2}},
      {"int", {ScalarKind::kSigned, 4}},
      {"int32", {ScalarKind::kSigned, 4}},
      {"uint", {ScalarKind::kUnsigned, 4}},
      {"uint32", {ScalarKind::kUnsigned, 4}},
      {"float", {ScalarKind::kFloat, 4}},
      {"float32", {ScalarKind::kFloat, 4}},
      {"double", {ScalarKind::kFloat, 8}},
      {"float64", {ScalarKind::kFloat, 8}},
  }};
  for (const Named& named : kTypes) {
    if (named.name == name) {
      return named.type;
    }
  }
  return std::nullopt;
}

class HeaderReader {
 public:
  explicit HeaderReader(LineReader& reader) : reader_(reader) {}

  Header read() {
    const std::optional<TextLine> first = reader_.next();
    if (!first || first->text != "ply") {
      reader_.fail(1, "not a PLY file: the first line must be 'ply'");
    }
    std::vector<std::string_view> words;
    while (const std::optional<TextLine> line = reader_.next_content()) {
      split_words(line->text, words);
      const std::string_view keyword = words.front();
      if (keyword == "comment" || keyword == "obj_info") {
        continue;
      }
      if (keyword == "format") {
        read_format(*line, words);
      } else if (keyword == "element") {
        read_element(*line, words);
      } else if (keyword == "property") {
        read_property(*line, words);
      } else if (keyword == "end_header") {
        return finish(*line);
      } else {
        reader_.fail(line->number, "unknown header keyword " + quoted(keyword));
      }
    }
    reader_.fail(reader_.last_line_number(), "the header ends without end_header");
  }

 private:
  void read_format(const TextLine& line, const std::vector<std::string_view>& words) {
    if (format_line_ != 0) {
      reader_.fail(line.number,
                   "format appears twice (first on line " + std::to_string(format_line_) + ")");
    }
    if (words.size() != 3) {
      reader_.fail(line.number, "format takes an encoding and a version");
    }
    if (words[1] == "ascii") {
      header_.format = Format::kAscii;
    } else if (words[1] == "binary_little_endian") {
      header_.format = Format::kBinaryLittleEndian;
    } else if (words[1] == "binary_big_endian") {
      header_.format = Format::kBinaryBigEndian;
    } else {
      reader_.fail(line.number, "unknown format " + quoted(words[1]) +
                                    " (expected ascii, binary_little_endian or binary_big_endian)");
    }
    if (words[2] != "1.0") {
      reader_.fail(line.number, "unsupported PLY version " + quoted(words[2]) + " (expected 1.0)");
    }
    format_line_ = line.number;
  }

  void read_element(const TextLine& line, const std::vector<std::string_view>& words) {
    if (words.size() != 3) {
      reader_.fail(line.number, "element takes a name and a count");
    }
    check_has_properties();
    for (const Element& element : header_.elements) {
      if (element.name == words[1]) {
        reader_.fail(line.number, "element " + quoted(words[1]) + " appears twice (first on line " +
                                      std::to_string(element.line) + ")");
      }
    }
    if (header_.elements.size() == kMaxElements) {
      reader_.fail(line.number, "more than " + std::to_string(kMaxElements) + " elements");
    }
    const std::optional<std::uint64_t> count = parse_unsigned(words[2]);
    if (!count || *count > kMaxInstances) {
      reader_.fail(line.number, "element " + quoted(words[1]) + ": count " + quoted(words[2]) +
                                    " is not a whole number up to " +
                                    std::to_string(kMaxInstances));
    }
    header_.elements.push_back(Element{words[1], *count, {}, line.number});
  }

  ScalarType scalar(const TextLine& line, std::string_view name) const {
    const std::optional<ScalarType> type = scalar_named(name);
    if (!type) {
      reader_.fail(line.number, "unknown property type " + quoted(name));
    }
    return *type;
  }

  void read_property(const TextLine& line, const std::vector<std::string_view>& words) {
    if (header_.elements.empty()) {
      reader_.fail(line.number, "property before any element");
    }
    Element& element = header_.elements.back();
    Property property;
    property.line = line.number;
    if (words.size() == 5 && words[1] == "list") {
      property.list_count_type = scalar(line, words[2]);
      if (property.list_count_type->kind == ScalarKind::kFloat) {
        reader_.fail(line.number,
                     "a list count must have an integer type, not " + quoted(words[2]));
      }
      property.type = scalar(line, words[3]);
      property.name = words[4];
    } else if (words.size() == 3 && words[1] != "list") {
      property.type = scalar(line, words[1]);
      property.name = words[2];
    } else {
      reader_.fail(line.number,
                   "property takes a type and a name, or 'list', two types and a name");
    }
    for (const Property& existing : element.properties) {
      if (existing.name == property.name) {
        reader_.fail(line.number, "property " + quoted(property.name) +
                                      " appears twice in element " + quoted(element.name));
      }
    }
    if (element.properties.size() == kMaxProperties) {
      reader_.fail(line.number, "more than " + std::to_string(kMaxProperties) +
                                    " properties in element " + quoted(element.name));
    }
    element.properties.push_back(property);
  }

  // An element with instances but no properties would take no bytes per instance.
  void check_has_properties() const {
    if (!header_.elements.empty() && header_.elements.back().count > 0 &&
        header_.elements.back().properties.empty()) {
      reader_.fail(header_.elements.back().line,
                   "element " + quoted(header_.elements.back().name) + " has no properties");
    }
  }

  Header finish(const TextLine& end_line) {
    check_has_properties();
    header_.end_line = end_line.number;
    header_.data_offset = reader_.offset();
    if (format_line_ == 0) {
      reader_.fail(end_line.number, "the header has no format line");
    }
    std::size_t vertex = 0;
    while (vertex < header_.elements.size() && header_.elements[vertex].name != "vertex") {
      ++vertex;
    }
    if (vertex == header_.elements.size()) {
      reader_.fail(end_line.number, "the header has no 'element vertex'");
    }
    header_.vertex_element = vertex;
    const Element& element = header_.elements[vertex];
    static constexpr std::array<std::string_view, 3> kAxes = {"x", "y", "z"};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      std::size_t p = 0;
      while (p < element.properties.size() && element.properties[p].name != kAxes[axis]) {
        ++p;
      }
      if (p == element.properties.size()) {
        reader_.fail(element.line, "element vertex has no property " + quoted(kAxes[axis]));
      }
      const Property& property = element.properties[p];
      if (property.list_count_type || property.type.kind != ScalarKind::kFloat) {
        reader_.fail(
            property.line,
            "property " + quoted(kAxes[axis]) + " must be a float or double, not " +
                (property.list_count_type ? std::string("a list") : describe(property.type)));
      }
      header_.xyz_properties[axis] = p;
    }
    return header_;
  }

  LineReader& reader_;
  Header header_;
  int format_line_ = 0;
};

std::string instance_label(const Element& element, std::uint64_t index) {
  return "element " + quoted(element.name) + ", instance " + std::to_string(index + 1) + " of " +
         std::to_string(element.count);
}

// Which property of an element is x, y and z; none match outside the vertex element.
struct Coordinates {
  static constexpr std::size_t kNone = ~std::size_t{0};
  std::array<std::size_t, 3> properties = {kNone, kNone, kNone};

  void store(std::size_t property, double value, Vec3& point) const {
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (properties[axis] == property) {
        point[axis] = value;
      }
    }
  }
};

Coordinates coordinates_of(const Header& header, std::size_t element) {
  Coordinates coordinates;
  if (element == header.vertex_element) {
    coordinates.properties = header.xyz_properties;
  }
  return coordinates;
}

// A list's item count must be a whole number of items the data can still hold.
bool valid_list_count(double count, std::uint64_t most) {
  return count >= 0.0 && count <= static_cast<double>(most);
}

// ASCII data: one instance per line, its values in the header's order (a list: its count,
// then its items).
class AsciiReader {
 public:
  AsciiReader(LineReader& reader, const Header& header) : reader_(reader), header_(header) {}

  std::vector<Vec3> read() {
    std::vector<Vec3> points;
    for (std::size_t e = 0; e < header_.elements.size(); ++e) {
      const Element& element = header_.elements[e];
      require_text_room(
          reader_, element.count, element.properties.size(), element.line,
          "element " + quoted(element.name) + ": " + std::to_string(element.count) + " instances");
      const bool is_vertex = e == header_.vertex_element;
      if (is_vertex) {
        points.reserve(element.count);
      }
      const Coordinates coordinates = coordinates_of(header_, e);
      for (std::uint64_t index = 0; index < element.count; ++index) {
        const Vec3 point = read_instance(element, index, coordinates);
        if (is_vertex && point.allFinite()) {
          points.push_back(point);
        }
      }
    }
    if (const std::optional<TextLine> line = reader_.next_content()) {
      reader_.fail(line->number, "data after the last element");
    }
    return points;
  }

 private:
  Vec3 read_instance(const Element& element, std::uint64_t index, const Coordinates& coordinates) {
    const std::optional<TextLine> line = reader_.next_content();
    if (!line) {
      reader_.fail(element.line, "element " + quoted(element.name) + ": expected " +
                                     std::to_string(element.count) + " instances, found " +
                                     std::to_string(index) + " (truncated)");
    }
    line_number_ = line->number;
    element_ = &element;
    index_ = index;
    split_words(line->text, words_);
    word_ = 0;
    Vec3 point = Vec3::Zero();
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const Property& property = element.properties[p];
      if (!property.list_count_type) {
        coordinates.store(p, next_value(property, property.type), point);
        continue;
      }
      const double items = next_value(property, *property.list_count_type);
      if (!valid_list_count(items, words_.size() - word_)) {
        fail("list " + quoted(property.name) + " announces " + quoted(words_[word_ - 1]) +
             " items, but the line holds " + std::to_string(words_.size() - word_) +
             " more values");
      }
      for (auto item = static_cast<std::uint64_t>(items); item > 0; --item) {
        next_value(property, property.type);
      }
    }
    if (word_ != words_.size()) {
      fail(std::to_string(words_.size() - word_) + " values too many");
    }
    return point;
  }

  double next_value(const Property& property, const ScalarType& type) {
    if (word_ == words_.size()) {
      fail("too few values (property " + quoted(property.name) + " is missing)");
    }
    const std::optional<double> value = parse_scalar_text(words_[word_], type);
    if (!value) {
      fail("property " + quoted(property.name) + ": " + quoted(words_[word_]) + " is not a " +
           describe(type));
    }
    ++word_;
    return *value;
  }

  [[noreturn]] void fail(const std::string& message) const {
    reader_.fail(line_number_, instance_label(*element_, index_) + ": " + message);
  }

  LineReader& reader_;
  const Header& header_;
  std::vector<std::string_view> words_;  // of the current line, reused
  // The instance being read, for messages.
  int line_number_ = 0;
  const Element* element_ = nullptr;
  std::uint64_t index_ = 0;
  std::size_t word_ = 0;  // the next word to read
};

// Binary data: instances back to back, each property in the header's order.
class BinaryReader {
 public:
  BinaryReader(std::string_view bytes, const Header& header, const LineReader& reader)
      : bytes_(bytes),
        header_(header),
        reader_(reader),
        order_(header.format == Format::kBinaryBigEndian ? ByteOrder::kBigEndian
                                                         : ByteOrder::kLittleEndian),
        offset_(header.data_offset) {}

  std::vector<Vec3> read() {
    std::vector<Vec3> points;
    for (std::size_t e = 0; e < header_.elements.size(); ++e) {
      const Element& element = header_.elements[e];
      if (element.count == 0) {
        continue;
      }
      // The smallest instance (empty lists) bounds how many the bytes left can hold, so a
      // hostile count fails here instead of reserving memory or looping.
      const std::uint64_t least_bytes = smallest_instance_bytes(element);
      if (element.count > remaining() / least_bytes) {
        reader_.fail(element.line, "element " + quoted(element.name) + ": " +
                                       std::to_string(element.count) + " instances of at least " +
                                       std::to_string(least_bytes) + " bytes from byte offset " +
                                       std::to_string(offset_) + ", but only " +
                                       std::to_string(remaining()) + " bytes follow (truncated)");
      }
      const bool is_vertex = e == header_.vertex_element;
      if (!is_vertex && !has_lists(element)) {
        offset_ += element.count * least_bytes;  // nothing to look at: skip in one step
        continue;
      }
      if (is_vertex) {
        points.reserve(element.count);
      }
      const Coordinates coordinates = coordinates_of(header_, e);
      for (std::uint64_t index = 0; index < element.count; ++index) {
        const Vec3 point = read_instance(element, index, coordinates);
        if (is_vertex && point.allFinite()) {
          points.push_back(point);
        }
      }
    }
    if (remaining() > 0) {
      reader_.fail(header_.end_line, std::to_string(remaining()) +
                                         " bytes after the last element, from byte offset " +
                                         std::to_string(offset_));
    }
    return points;
  }

 private:
  std::size_t remaining() const { return bytes_.size() - offset_; }

  static bool has_lists(const Element& element) {
    for (const Property& property : element.properties) {
      if (property.list_count_type) {
        return true;
      }
    }
    return false;
  }

  static std::uint64_t smallest_instance_bytes(const Element& element) {
    std::uint64_t bytes = 0;
    for (const Property& property : element.properties) {
      bytes += property.list_count_type ? property.list_count_type->size : property.type.size;
    }
    return bytes;  // at least 1: the header refuses elements without properties
  }

  double take(const ScalarType& type, const Element& element, std::uint64_t index) {
    if (type.size > remaining()) {
      fail(element, index, "data ends (truncated)");
    }
    const double value = decode_scalar(bytes_.substr(offset_, type.size), type, order_);
    offset_ += type.size;
    return value;
  }

  Vec3 read_instance(const Element& element, std::uint64_t index, const Coordinates& coordinates) {
    Vec3 point = Vec3::Zero();
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const Property& property = element.properties[p];
      if (!property.list_count_type) {
        coordinates.store(p, take(property.type, element, index), point);
        continue;
      }
      const std::size_t count_at = offset_;
      const double items = take(*property.list_count_type, element, index);
      if (!valid_list_count(items, remaining() / property.type.size)) {
        const std::size_t left = remaining();
        offset_ = count_at;
        fail(element, index,
             "list " + quoted(property.name) + " announces " +
                 std::to_string(static_cast<std::int64_t>(items)) + " items, but only " +
                 std::to_string(left) + " bytes follow");
      }
      offset_ += static_cast<std::size_t>(items) * property.type.size;
    }
    return point;
  }

  [[noreturn]] void fail(const Element& element, std::uint64_t index,
                         const std::string& message) const {
    reader_.fail(element.line, instance_label(element, index) + " at byte offset " +
                                   std::to_string(offset_) + ": " + message);
  }

  std::string_view bytes_;
  const Header& header_;
  const LineReader& reader_;
  ByteOrder order_;
  std::size_t offset_;
};

}  // namespace

std::vector<Vec3> parse_ply(std::string_view bytes, const std::string& source) {
  if (bytes.empty()) {
    throw InputError(source, "empty file");
  }
  LineReader reader(bytes, source);
  const Header header = HeaderReader(reader).read();
  if (header.format == Format::kAscii) {
    return AsciiReader(reader, header).read();
  }
  return BinaryReader(bytes, header, reader).read();
}

}  // namespace tava
