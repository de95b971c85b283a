#include "tava/scenario/risk_config.hpp"

#include <functional>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "scenario/risk_config_reader.hpp"
#include "scenario/yaml_document.hpp"
#include "scenario/yaml_reader.hpp"
#include "tava/core/angles.hpp"
#include "tava/core/error.hpp"
#include "tava/io/file_bytes.hpp"
#include "tava/risk/risk_element.hpp"

namespace tava {
namespace {

// Keys that carry the element's quantity: angles are written in degrees with a "_deg" suffix
// and converted to radians, every other quantity is in its own unit (metres, contacts).
struct QuantityKeys {
  const char* per;
  const char* rise;
  const char* fall;
  const char* x;
  double to_internal;  // factor from the file's unit to the model's
};

constexpr QuantityKeys kPlainKeys{"per", "rise", "fall", "x", 1.0};
constexpr QuantityKeys kAngleKeys{"per_deg", "rise_deg", "fall_deg", "x_deg", deg_to_rad(1.0)};

std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

double read_probability(const YamlReader& value) {
  const double probability = value.number();
  if (probability < 0.0 || probability > 1.0) {
    value.fail("must be a probability from 0 to 1, got " + number_text(probability));
  }
  return probability;
}

// A list [low, high] of two numbers with low <= high, converted by `scale`.
std::pair<double, double> read_interval(const YamlReader& value, double scale) {
  const std::vector<YamlReader> ends = value.items();
  if (ends.size() != 2) {
    value.fail("must be a list of two numbers [start, end], got " + std::to_string(ends.size()) +
               " items");
  }
  const double low = ends[0].number();
  const double high = ends[1].number();
  if (high < low) {
    ends[1].fail("must be at least the start (" + number_text(low) + "), got " + number_text(high));
  }
  return {low * scale, high * scale};
}

ProportionalMapping read_proportional(const YamlReader& value, const QuantityKeys& keys) {
  value.expect_keys({"probability", keys.per, "cap"});
  const double probability = read_probability(value.required("probability"));
  const YamlReader per = value.required(keys.per);
  const double reference = per.positive_number();
  const double cap = value.optional_or("cap", 1.0, read_probability);
  return ProportionalMapping::through(probability, reference * keys.to_internal, cap);
}

TrapezoidMapping read_trapezoid(const YamlReader& value, const QuantityKeys& keys) {
  value.expect_keys({keys.rise, keys.fall, "peak", "base"});
  TrapezoidMapping shape;
  std::optional<YamlReader> rise_node = value.optional(keys.rise);
  if (rise_node) {
    std::tie(shape.a, shape.b) = read_interval(*rise_node, keys.to_internal);
  }
  if (const std::optional<YamlReader> fall = value.optional(keys.fall)) {
    std::tie(shape.c, shape.d) = read_interval(*fall, keys.to_internal);
    if (rise_node && shape.c < shape.b) {
      fall->fail("must start at or after the end of '" + std::string(keys.rise) + "'");
    }
  }
  shape.peak = read_probability(value.required("peak"));
  shape.base = value.optional_or("base", 0.0, read_probability);
  return shape;
}

TableMapping read_table(const YamlReader& value, const QuantityKeys& keys) {
  value.expect_keys({keys.x, "probability"});
  TableMapping shape;
  const YamlReader x_node = value.required(keys.x);
  const std::vector<YamlReader> xs = x_node.items();
  if (xs.empty()) {
    x_node.fail("must hold at least one point");
  }
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double x = xs[i].number();
    if (i > 0 && !(x * keys.to_internal > shape.x.back())) {
      xs[i].fail("must be greater than the point before it; the table must be sorted");
    }
    shape.x.push_back(x * keys.to_internal);
  }
  const YamlReader probability_node = value.required("probability");
  for (const YamlReader& item : probability_node.items()) {
    shape.probability.push_back(read_probability(item));
  }
  if (shape.probability.size() != shape.x.size()) {
    probability_node.fail("must hold one probability per point of '" + std::string(keys.x) + "' (" +
                          std::to_string(shape.x.size()) + "), got " +
                          std::to_string(shape.probability.size()));
  }
  return shape;
}

void read_element(const YamlReader& entry, RiskElementKind kind, ElementConfig& config) {
  entry.expect_keys({"enabled", "proportional", "trapezoid", "table"});
  config.enabled = entry.optional_or("enabled", config.enabled, std::mem_fn(&YamlReader::boolean));
  const QuantityKeys& keys = element_quantity_is_angle(kind) ? kAngleKeys : kPlainKeys;
  std::optional<YamlReader> mapping_node;
  for (const char* shape : {"proportional", "trapezoid", "table"}) {
    if (std::optional<YamlReader> candidate = entry.optional(shape)) {
      if (mapping_node) {
        candidate->fail("an element takes one mapping, but '" +
                        mapping_node->key_path().substr(entry.key_path().size() + 1) +
                        "' is given too");
      }
      mapping_node = std::move(candidate);
    }
  }
  if (!mapping_node) {
    return;  // keeps the default mapping
  }
  const std::string shape = mapping_node->key_path().substr(entry.key_path().size() + 1);
  try {
    if (shape == "proportional") {
      config.mapping = read_proportional(*mapping_node, keys);
    } else if (shape == "trapezoid") {
      config.mapping = read_trapezoid(*mapping_node, keys);
    } else {
      config.mapping = read_table(*mapping_node, keys);
    }
  } catch (const std::invalid_argument& error) {
    // The checks above report at the exact line; this catches whatever the model still refuses.
    mapping_node->fail(error.what());
  }
}

}  // namespace

RiskConfig read_risk_config(const YamlReader& node) {
  node.expect_keys({"profile", "calibration_step", "max_risk", "elements"});
  RiskConfig config;
  if (const std::optional<YamlReader> profile = node.optional("profile")) {
    const std::string name = profile->text();
    const std::optional<RiskProfile> kind = risk_profile_from_name(name);
    if (!kind) {
      std::string names;
      for (std::size_t i = 0; i < kRiskProfileCount; ++i) {
        names += (i == 0 ? "" : ", ");
        names += risk_profile_name(static_cast<RiskProfile>(i));
      }
      profile->fail("unknown risk profile '" + name + "'; the profiles are " + names);
    }
    config = risk_profile(*kind);
  }
  if (const std::optional<YamlReader> step = node.optional("calibration_step")) {
    config.calibration_step = step->positive_number();
  }
  if (const std::optional<YamlReader> cap = node.optional("max_risk")) {
    config.max_risk = read_probability(*cap);
    if (config.max_risk == 0.0) {
      cap->fail("must be above 0: a cap of 0 refuses every state with any risk");
    }
  }
  const std::optional<YamlReader> elements = node.optional("elements");
  if (!elements) {
    return config;
  }
  elements->expect_keys({"obstacle_distance", "visibility", "action_length", "turn",
                         "tether_length", "contact_count", "motion_singularity"});
  for (std::size_t i = 0; i < kRiskElementKindCount; ++i) {
    const auto kind = static_cast<RiskElementKind>(i);
    const std::string name(element_name(kind));
    if (const std::optional<YamlReader> entry = elements->optional(name.c_str())) {
      read_element(*entry, kind, config.element(kind));
    }
  }
  return config;
}

RiskConfig parse_risk_config(const std::string& text, const std::string& source) {
  const YAML::Node document = load_yaml_document(text, source);
  if (document.IsNull()) {
    throw InputError(source, 1,
                     "the file holds no risk configuration; it needs the key 'elements' (see "
                     "docs/formats.md, \"Risk configuration\")");
  }
  return read_risk_config(YamlReader(document, source));
}

RiskConfig load_risk_config(const std::string& path) {
  return parse_risk_config(read_file_bytes(path, YamlLimits{}.max_bytes), path);
}

}  // namespace tava
