// Loading YAML text safely: size and nesting limits first, then yaml-cpp, with every parser
// failure reported as InputError at its line.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

namespace tava {

struct YamlLimits {
  std::size_t max_bytes = std::size_t{1} << 20;  // larger human-edited files are mistakes
  int max_nesting = 64;                          // deeper trees would strain the recursive parser
};

// The deepest nesting of collections in the text, estimated without parsing: open flow
// brackets plus open block levels (indentation steps and "- "/"? " indicators). It may
// over-count (brackets inside plain scalars), which only makes the limit stricter.
int estimate_yaml_nesting(const std::string& text);

// Parses one YAML document. Throws InputError(source, line, ...) on text over the limits, on
// a syntax error, or when anything follows the first document. Empty text gives a null node.
YAML::Node load_yaml_document(const std::string& text, const std::string& source,
                              const YamlLimits& limits = {});

}  // namespace tava
