// Strict, typed reading of a YAML tree. Each value carries its key path ("map.objects[2].box")
// and line, so every complaint reads "file:line: key 'map.resolution': must be ..., got -1".
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "tava/core/types.hpp"
#include "tava/map/voxel_map.hpp"

namespace tava {

class YamlReader {
 public:
  // The document's top level. `source` names the file in errors.
  YamlReader(const YAML::Node& root, const std::string& source);

  const std::string& key_path() const { return key_path_; }
  // 1-based line of the value, or of its key when the value has no position of its own.
  int line() const;

  // Mappings. `expect_keys` checks that this is a mapping whose keys are all in `allowed`,
  // each written once; `required` and `optional` then fetch the values.
  void expect_keys(std::initializer_list<const char*> allowed) const;
  void expect_keys(const std::vector<std::string>& allowed) const;
  bool has(const char* key) const;
  YamlReader required(const char* key) const;
  std::optional<YamlReader> optional(const char* key) const;

  // Sequences: the items, each named "path[i]".
  std::vector<YamlReader> items() const;

  // Scalars. Numbers must be finite; text must be a non-empty scalar without control bytes.
  double number() const;
  double positive_number() const;
  double non_negative_number() const;
  int integer(int min, int max) const;
  bool boolean() const;
  std::string text() const;
  Vec3 vec3() const;   // a sequence of exactly three numbers
  Rgb colour() const;  // "#rrggbb"

  // Reads an optional value with `read`, or returns `fallback` when the key is absent.
  template <typename Value, typename Read>
  Value optional_or(const char* key, Value fallback, Read read) const {
    const std::optional<YamlReader> value = optional(key);
    return value ? read(*value) : fallback;
  }

  // Throws InputError at this value's line: "key 'PATH': what".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  YamlReader(const YAML::Node& node, std::string key_path, int key_line, std::string source);

  void expect_map() const;
  std::string describe() const;  // what was found, for "got ..." in messages
  [[noreturn]] void fail_expected(const std::string& expected) const;
  std::string child_path(const std::string& key) const;

  YAML::Node node_;
  std::string key_path_;  // empty at the top level
  int key_line_;          // where the key that names this value was written
  std::string source_;
};

}  // namespace tava
