// A tuning file: the live system's settings that neither the scenario nor a command-line option
// sets (the control loop, the recorder, the mission's fault rules, the executor's timeouts, the
// follower's gains, the simulator's physics), each key optional, each default the library's.
// What the scenario gives (tether length, rate limits, hover height) and what an option sets
// (--hold, --localization, --hover-wander, ...) is not in it. docs/formats.md, "Tuning files".
#pragma once

#include <string>

#include "tava/assist/mission.hpp"
#include "tava/runtime/control_loop.hpp"
#include "tava/runtime/recorder.hpp"
#include "tava/sim/tethered_uav_sim.hpp"

namespace tava {

struct Tuning {
  ControlLoopConfig loop;   // `loop`
  RecorderConfig recorder;  // `recorder`
  MissionConfig mission;    // `mission`, `executor` (mission.executor), `follower` (its follower)
  SimConfig sim;            // `sim`
};

// The tuning in `text`, over the library's defaults. InputError "source:line: key 'PATH': ..."
// for an unknown key, a value of the wrong type or out of range; nothing is half-read.
Tuning parse_tuning(const std::string& text, const std::string& source);
Tuning load_tuning(const std::string& path);

// Every key as a Markdown table: key, default, meaning (docs/formats.md lists it).
std::string tuning_reference();

}  // namespace tava
