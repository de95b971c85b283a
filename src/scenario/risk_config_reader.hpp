// Reading a risk configuration from a YAML mapping, so that a scenario file can embed one as
// well as a risk file holding one at its top level.
#pragma once

#include "scenario/yaml_reader.hpp"
#include "tava/risk/risk_model.hpp"

namespace tava {

// `node` is the mapping with the keys `profile`, `calibration_step`, `max_risk` and `elements`
// (the top level of a risk file): the profile first, the other keys overriding it.
RiskConfig read_risk_config(const YamlReader& node);

}  // namespace tava
