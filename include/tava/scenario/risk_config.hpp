// Reading a risk configuration (the elements in use and their probability mappings) from YAML.
// The format is docs/formats.md, "Risk configuration"; config/risk-default.yaml holds the
// defaults of RiskConfig with the source of every constant.
#pragma once

#include <string>

#include "tava/risk/risk_model.hpp"

namespace tava {

// Parses and validates a risk configuration file. Unknown keys or element names, wrong types,
// probabilities outside [0, 1], unsorted tables or corners are InputError with the file, line
// and key. An element the file leaves out keeps its default (RiskConfig{}).
RiskConfig load_risk_config(const std::string& path);
// The same from text in memory; `source` names it in errors.
RiskConfig parse_risk_config(const std::string& text, const std::string& source);

}  // namespace tava
