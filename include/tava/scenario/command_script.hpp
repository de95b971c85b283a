// Command scripts: operator commands at times of a run's clock, for `tava run` and tests
// (docs/formats.md, "Command scripts").
#pragma once

#include <string>
#include <vector>

#include "tava/assist/mission.hpp"

namespace tava {

// Reads a command script. Throws InputError ("file:line: key 'commands[2].at': ...") on
// malformed YAML, unknown keys or commands, times that are negative, not finite or out of
// order, and `confirmed` on anything but motor_stop; nothing is returned then.
std::vector<TimedCommand> parse_command_script(const std::string& text, const std::string& source);
std::vector<TimedCommand> load_command_script(const std::string& path);

}  // namespace tava
