// The command-line options that say how a viewpoint is chosen (`tava plan`, `tava assist`,
// `tava run`).
#pragma once

#include "tava/plan/viewpoint_selection.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace tava::cli {

// Adds --rule utility|budget, --risk-budget R and --pareto (docs/formats.md, "tava plan").
void add_selection_options(CLI::App& command, SelectionConfig& selection);

}  // namespace tava::cli
