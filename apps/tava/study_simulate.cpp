// `tava study simulate --viewpoints V.csv --subjects N --seed K [--out trials.csv]`: a
// synthetic study around the paper's published manifolds (data/viewpoint-study/README.md).
#include <spdlog/spdlog.h>

#include <algorithm>

#include "cli_common.hpp"
#include "tava/viewpoint/study_simulation.hpp"

namespace tava::cli {
namespace {

struct StudySimulateOptions {
  std::string viewpoints;
  int subjects = 0;
  std::uint64_t seed = 0;
  std::string out;
};

int run_study_simulate(const StudySimulateOptions& options) {
  const ViewpointTable viewpoints = read_viewpoints(options.viewpoints);
  const TrialTable trials =
      simulate_study(viewpoints, paper_latent_field(), options.subjects, options.seed);
  const std::string text = format_trials_csv(trials, viewpoints);
  write_text(text, options.out);
  spdlog::info("simulated {} subjects, {} trials over {} viewpoints (seed {}){}", options.subjects,
               trials.trials.size(), viewpoints.viewpoints.size(), options.seed,
               options.out.empty() ? "" : "; wrote " + options.out);
  return 0;
}

}  // namespace

void add_study_simulate(CLI::App& study_command, CommandList& commands) {
  auto options = std::make_shared<StudySimulateOptions>();
  CLI::App* command =
      study_command.add_subcommand("simulate", "synthetic trials around the paper's manifolds");
  command->add_option("--viewpoints", options->viewpoints, "viewpoints CSV")->required();
  command->add_option("--subjects", options->subjects, "number of subjects")
      ->required()
      ->check(CLI::Range(1, 100000));
  command->add_option("--seed", options->seed, "random seed (same seed, same file)")->required();
  command->add_option("--out", options->out, "trials CSV (default: stdout)");
  commands.push_back({command, [options] { return run_study_simulate(*options); }});
}

}  // namespace tava::cli
