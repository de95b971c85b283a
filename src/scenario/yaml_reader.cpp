#include "scenario/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "tava/core/error.hpp"
#include "tava/io/number_text.hpp"

namespace tava {
namespace {

int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

// yaml-cpp tags a quoted scalar "!": it was written as text, never as a number or a flag.
bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

// Edit distance, for "did you mean" hints on misspelt keys (keys are short).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The key as typed when it is short and printable; escaped and cut otherwise, so a hostile key
// cannot flood or garble the message.
std::string displayable_key(const std::string& key) {
  const bool plain = key.size() <= 64 && std::all_of(key.begin(), key.end(), [](unsigned char c) {
                       return c >= 0x20 && c < 0x7f && c != '\'';
                     });
  return plain ? key : tava::quoted(key);
}

std::string unknown_key_message(const std::string& key, const std::vector<std::string>& allowed) {
  std::string hint;
  std::string list;
  for (const std::string& candidate : allowed) {
    list += (list.empty() ? "" : ", ") + candidate;
    // A near miss (up to two edits, fewer for short keys), or the key without its unit suffix
    // ("yaw" for "yaw_deg").
    const bool unit_missing = candidate.rfind(key + "_", 0) == 0;
    const bool near_miss = key.size() < 64 && edit_distance(key, candidate) <=
                                                  std::min<std::size_t>(2, key.size() / 2);
    if (hint.empty() && (unit_missing || near_miss)) {
      hint = " (did you mean '" + candidate + "'?)";
    }
  }
  return "unknown key" + hint + "; allowed keys here: " + list;
}

}  // namespace

YamlReader::YamlReader(const YAML::Node& root, const std::string& source)
    : YamlReader(root, "", std::max(line_of(root), 1), source) {}

YamlReader::YamlReader(const YAML::Node& node, std::string key_path, int key_line,
                       std::string source)
    : node_(node),
      key_path_(std::move(key_path)),
      key_line_(key_line),
      source_(std::move(source)) {}

int YamlReader::line() const {
  // A null value's mark points at the next token, often on a later line: use the key's.
  const int own = node_.IsNull() ? 0 : line_of(node_);
  return own > 0 ? own : key_line_;
}

void YamlReader::fail(const std::string& what) const {
  throw InputError(source_, line(), key_path_.empty() ? what : "key '" + key_path_ + "': " + what);
}

void YamlReader::fail_expected(const std::string& expected) const {
  fail("must be " + expected + ", got " + describe());
}

std::string YamlReader::describe() const {
  switch (node_.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return tava::quoted(node_.Scalar());
    default:
      return "nothing";
  }
}

std::string YamlReader::child_path(const std::string& key) const {
  return key_path_.empty() ? key : key_path_ + "." + key;
}

void YamlReader::expect_map() const {
  if (!node_.IsMap()) {
    fail_expected(key_path_.empty() ? "a mapping of keys to values at the top level"
                                    : "a mapping of keys to values");
  }
}

void YamlReader::expect_keys(std::initializer_list<const char*> allowed) const {
  expect_keys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlReader::expect_keys(const std::vector<std::string>& allowed) const {
  expect_map();
  std::map<std::string, int> first_line_of_key;
  for (const auto& entry : node_) {
    const YamlReader key(entry.first, key_path_, line_of(entry.first), source_);
    if (!entry.first.IsScalar()) {
      key.fail("keys must be plain names, got " + key.describe());
    }
    const std::string& name = entry.first.Scalar();
    const bool known = std::find(allowed.begin(), allowed.end(), name) != allowed.end();
    const YamlReader named(entry.first, child_path(displayable_key(name)), key.line(), source_);
    if (!known) {
      named.fail(unknown_key_message(name, allowed));
    }
    const auto [earlier, inserted] = first_line_of_key.emplace(name, key.line());
    if (!inserted) {
      named.fail("written twice (first at line " + std::to_string(earlier->second) + ")");
    }
  }
}

bool YamlReader::has(const char* key) const { return optional(key).has_value(); }

std::optional<YamlReader> YamlReader::optional(const char* key) const {
  expect_map();
  for (const auto& entry : node_) {
    if (entry.first.IsScalar() && entry.first.Scalar() == key) {
      return YamlReader(entry.second, child_path(key), line_of(entry.first), source_);
    }
  }
  return std::nullopt;
}

YamlReader YamlReader::required(const char* key) const {
  std::optional<YamlReader> value = optional(key);
  if (!value) {
    throw InputError(source_, key_line_ > 0 ? key_line_ : line(),
                     "key '" + child_path(key) + "': required, but missing");
  }
  return *value;
}

std::vector<YamlReader> YamlReader::items() const {
  if (!node_.IsSequence()) {
    fail_expected("a list");
  }
  std::vector<YamlReader> result;
  result.reserve(node_.size());
  std::size_t index = 0;
  for (const auto& item : node_) {
    const int item_line = line_of(item);
    result.push_back(YamlReader(item, key_path_ + "[" + std::to_string(index) + "]",
                                item_line > 0 ? item_line : line(), source_));
    ++index;
  }
  return result;
}

double YamlReader::number() const {
  if (!node_.IsScalar() || is_quoted(node_)) {
    fail_expected("a number");
  }
  std::string written = node_.Scalar();
  std::transform(written.begin(), written.end(), written.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool yaml_special = written.find(".inf") != std::string::npos || written == ".nan";
  const std::optional<double> value = parse_real(node_.Scalar());
  if (yaml_special || (value && !std::isfinite(*value))) {
    fail("must be a finite number, got " + tava::quoted(node_.Scalar()));
  }
  if (!value) {
    fail_expected("a number");
  }
  return *value;
}

double YamlReader::positive_number() const {
  const double value = number();
  if (!(value > 0.0)) {
    fail("must be a positive number, got " + node_.Scalar());
  }
  return value;
}

double YamlReader::non_negative_number() const {
  const double value = number();
  if (value < 0.0) {
    fail("must be zero or positive, got " + node_.Scalar());
  }
  return value;
}

int YamlReader::integer(int min, int max) const {
  const std::string range =
      "a whole number from " + std::to_string(min) + " to " + std::to_string(max);
  if (!node_.IsScalar() || is_quoted(node_)) {
    fail_expected(range);
  }
  const std::optional<std::int64_t> value = parse_signed(node_.Scalar());
  if (!value || *value < min || *value > max) {
    fail_expected(range);
  }
  return static_cast<int>(*value);
}

bool YamlReader::boolean() const {
  if (node_.IsScalar() && !is_quoted(node_)) {
    const std::string& written = node_.Scalar();
    if (written == "true" || written == "True" || written == "TRUE") {
      return true;
    }
    if (written == "false" || written == "False" || written == "FALSE") {
      return false;
    }
  }
  fail_expected("true or false");
}

std::string YamlReader::text() const {
  if (!node_.IsScalar() || node_.Scalar().empty()) {
    fail_expected("non-empty text");
  }
  const std::string& written = node_.Scalar();
  if (std::any_of(written.begin(), written.end(),
                  [](unsigned char c) { return c < 0x20 || c == 0x7f; })) {
    fail("must be text without control characters, got " + tava::quoted(written));
  }
  return written;
}

Vec3 YamlReader::vec3() const {
  if (!node_.IsSequence() || node_.size() != 3) {
    fail_expected("a list of three numbers [x, y, z]");
  }
  const std::vector<YamlReader> coordinates = items();
  return {coordinates[0].number(), coordinates[1].number(), coordinates[2].number()};
}

Rgb YamlReader::colour() const {
  const std::string expected = "a colour \"#rrggbb\" in quotes (unquoted, # starts a comment)";
  if (!node_.IsScalar()) {
    fail_expected(expected);
  }
  const std::string& written = node_.Scalar();
  const bool well_formed = written.size() == 7 && written[0] == '#' &&
                           std::all_of(written.begin() + 1, written.end(),
                                       [](unsigned char c) { return std::isxdigit(c) != 0; });
  if (!well_formed) {
    fail_expected(expected);
  }
  Rgb rgb{};
  for (std::size_t channel = 0; channel < 3; ++channel) {
    rgb[channel] =
        static_cast<std::uint8_t>(std::stoi(written.substr(1 + 2 * channel, 2), nullptr, 16));
  }
  return rgb;
}

}  // namespace tava
