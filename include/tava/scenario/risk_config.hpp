// Reading a risk configuration (a profile, the elements in use and their probability mappings,
// the risk cap) from YAML. The format is docs/formats.md, "Risk configuration";
// config/risk-field.yaml (the default) and config/risk-paper.yaml hold the two profiles with the
// reason for every constant.
#pragma once

#include <string>

#include "tava/risk/risk_model.hpp"

namespace tava {

// Parses and validates a risk configuration file. Unknown keys, profiles or element names,
// wrong types, probabilities outside [0, 1], unsorted tables or corners are InputError with the
// file, line and key. What the file leaves out keeps the value of its `profile` (RiskConfig{},
// the field profile, when it names none).
RiskConfig load_risk_config(const std::string& path);
// The same from text in memory; `source` names it in errors.
RiskConfig parse_risk_config(const std::string& text, const std::string& source);

}  // namespace tava
