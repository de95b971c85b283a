// The command-line options of the commands that fly the simulator (`tava fly`, `tava assist`).
#pragma once

#include "tava/session/flight_setup.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace tava::cli {

// Adds --primitive, --trace, --localization, --hover-wander, --plausibility-margin,
// --sim-tension, --prior-tension and --wander-radius (docs/formats.md, "tava fly").
void add_flight_options(CLI::App& command, FlightSettings& options);

}  // namespace tava::cli
