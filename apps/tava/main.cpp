// The `tava` command: one program, one subcommand per file (docs/architecture.md).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli_common.hpp"
#include "tava/core/error.hpp"

namespace tava::cli {
void add_risk_eval(CLI::App& risk_command, CommandList& commands);  // risk_eval.cpp
}  // namespace tava::cli

namespace {

int exit_code(tava::ExitCode code) { return static_cast<int>(code); }

// Runs a parsed subcommand, turning errors into the documented exit codes.
int run_guarded(const std::function<int()>& run) {
  try {
    return run();
  } catch (const tava::UsageError& error) {
    spdlog::error("{}", error.what());
    return exit_code(tava::ExitCode::kUsage);
  } catch (const tava::InputError& error) {
    spdlog::error("{}", error.what());
    return exit_code(tava::ExitCode::kBadInput);
  } catch (const tava::InfeasibleError& error) {
    spdlog::error("no feasible answer: {}", error.what());
    return exit_code(tava::ExitCode::kInfeasible);
  } catch (const std::exception& error) {
    spdlog::error("{}", error.what());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Logs and the human summary go to stderr; stdout carries only results.
  auto logger = spdlog::stderr_color_mt("tava");
  logger->set_pattern("%^[%l]%$ %v");
  spdlog::set_default_logger(logger);

  CLI::App app{"tava: tethered aerial visual assistance"};
  app.require_subcommand(1);
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "only warnings and errors on stderr");

  tava::cli::CommandList commands;
  CLI::App* map = app.add_subcommand("map", "inspect, export and draw a scenario's map");
  map->require_subcommand(1);
  tava::cli::add_map_info(*map, commands);
  tava::cli::add_map_export(*map, commands);
  tava::cli::add_map_render(*map, commands);
  tava::cli::add_cluster(app, commands);
  CLI::App* study = app.add_subcommand("study", "analyze or simulate a viewpoint study");
  study->require_subcommand(1);
  tava::cli::add_study_simulate(*study, commands);
  tava::cli::add_study_analyze(*study, commands);
  tava::cli::add_viewpoints(app, commands);
  tava::cli::add_plan(app, commands);
  tava::cli::add_fly(app, commands);
  tava::cli::add_assist(app, commands);
  CLI::App* tether = app.add_subcommand("tether", "plan the tether's contacts along a path");
  tether->require_subcommand(1);
  tava::cli::add_tether_contacts(*tether, commands);
  CLI::App* risk = app.add_subcommand("risk", "evaluate the formal risk of a path");
  risk->require_subcommand(1);
  tava::cli::add_risk_eval(*risk, commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : exit_code(tava::ExitCode::kUsage);
  }
  if (quiet) spdlog::set_level(spdlog::level::warn);
  for (const tava::cli::Command& command : commands) {
    if (command.app->parsed()) {
      return run_guarded(command.run);
    }
  }
  std::cerr << app.help();
  return exit_code(tava::ExitCode::kUsage);
}
