// `tava study analyze --trials T.csv --viewpoints V.csv [--cutoff 1.15] [--depth 2]
// [--exclude s1,s2] [--affordance-cutoff NAME=C] [--out manifolds.json] [--figure F.svg]`:
// the study's ranked viewpoint manifolds per affordance (docs/formats.md "manifolds.json").
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

#include "cli_common.hpp"
#include "tava/core/angles.hpp"
#include "tava/io/number_text.hpp"
#include "tava/render/manifold_figure.hpp"
#include "tava/viewpoint/study.hpp"

namespace tava::cli {
namespace {

struct StudyAnalyzeOptions {
  std::string trials;
  std::string viewpoints;
  double cutoff = ClusteringConfig{}.cutoff;
  int depth = ClusteringConfig{}.depth;
  std::vector<std::string> excluded;
  std::vector<std::string> affordance_cutoffs;  // NAME=CUTOFF
  std::string out;
  std::string figure;
};

StudyConfig config_of(const StudyAnalyzeOptions& options) {
  StudyConfig config;
  config.clustering.cutoff = options.cutoff;
  config.clustering.depth = options.depth;
  config.excluded_subjects = options.excluded;
  for (const std::string& entry : options.affordance_cutoffs) {
    const std::size_t equals = entry.find('=');
    const std::optional<double> cutoff =
        equals == std::string::npos ? std::nullopt : parse_real(entry.substr(equals + 1));
    if (equals == 0 || !cutoff || !std::isfinite(*cutoff) || *cutoff < 0.0) {
      throw UsageError("--affordance-cutoff wants NAME=CUTOFF with a cutoff >= 0, got " +
                       tava::quoted(entry));
    }
    config.cutoff_by_affordance[entry.substr(0, equals)] = *cutoff;
  }
  return config;
}

nlohmann::json ids_of(const ViewpointTable& viewpoints, const std::vector<std::size_t>& indices) {
  nlohmann::json ids = nlohmann::json::array();
  for (const std::size_t index : indices) ids.push_back(viewpoints.viewpoints[index].id);
  return ids;
}

nlohmann::json affordance_json(const AffordanceManifolds& result,
                               const ViewpointTable& viewpoints) {
  const ManifoldClustering& clustering = result.clustering;
  nlohmann::json valued = nlohmann::json::array();
  for (std::size_t k = 0; k < result.viewpoints.size(); ++k) {
    const Viewpoint& viewpoint = viewpoints.viewpoints[result.viewpoints[k]];
    valued.push_back({{"id", viewpoint.id},
                      {"group", viewpoint.group},
                      {"elevation_deg", rad_to_deg(viewpoint.elevation)},
                      {"azimuth_deg", rad_to_deg(viewpoint.azimuth)},
                      {"value", result.values[k]},
                      {"manifold", clustering.rank_of[k]},
                      {"trials", result.trial_counts[k]}});
  }
  nlohmann::json manifolds = nlohmann::json::array();
  for (const Manifold& manifold : clustering.manifolds) {
    std::vector<std::size_t> members;
    for (const std::size_t member : manifold.members) members.push_back(result.viewpoints[member]);
    manifolds.push_back({{"rank", manifold.rank},
                         {"value", manifold.value},
                         {"viewpoints", ids_of(viewpoints, members)}});
  }
  nlohmann::json linkage = nlohmann::json::array();
  for (const Merge& merge : clustering.linkage) {
    linkage.push_back({merge.first, merge.second, merge.height, merge.size});
  }
  nlohmann::json inconsistency = nlohmann::json::array();
  for (const Inconsistency& row : clustering.inconsistency) {
    inconsistency.push_back({row.mean, row.std, row.count, row.coefficient});
  }
  return {{"cutoff", result.cutoff},
          {"viewpoints", valued},
          {"manifolds", manifolds},
          {"leaves", ids_of(viewpoints, result.viewpoints)},
          {"linkage", linkage},
          {"inconsistency", inconsistency},
          {"labels", clustering.labels},
          {"unobserved_viewpoints", ids_of(viewpoints, result.unobserved)}};
}

nlohmann::json result_json(const StudyResult& result, const StudyConfig& config,
                           const TrialTable& trials, const ViewpointTable& viewpoints) {
  nlohmann::json outliers = nlohmann::json::array();
  for (const OutlierRejection& rejection : result.outliers) {
    const Trial& trial = trials.trials[rejection.trial];
    outliers.push_back({{"subject", trial.subject},
                        {"affordance", trial.affordance},
                        {"viewpoint", viewpoints.viewpoints[trial.viewpoint].id},
                        {"time_s", trial.time_s},
                        {"median_s", rejection.median_s},
                        {"scaled_mad_s", rejection.scaled_mad_s},
                        {"line", trial.line}});
  }
  nlohmann::json affordances = nlohmann::json::object();
  for (const AffordanceManifolds& affordance : result.affordances) {
    affordances[affordance.affordance] = affordance_json(affordance, viewpoints);
  }
  std::size_t used = 0;
  for (const double score : result.scores) used += std::isnan(score) ? 0 : 1;
  return {{"trials_file", trials.source},
          {"viewpoints_file", viewpoints.source},
          {"config",
           {{"time_weight", config.weights.time},
            {"error_weight", config.weights.errors},
            {"outlier_threshold_mads", config.outliers.threshold},
            {"mad_scale", config.outliers.mad_scale},
            {"cutoff", config.clustering.cutoff},
            {"depth", config.clustering.depth},
            {"cutoff_by_affordance", config.cutoff_by_affordance},
            {"excluded_subjects", config.excluded_subjects},
            {"metric", "seuclidean"},
            {"samples", "radius_m, elevation_deg, azimuth_deg, value"}}},
          {"subjects_used", result.subjects_used},
          {"trials", trials.trials.size()},
          {"trials_scored", used},
          {"outliers", outliers},
          {"affordances", affordances}};
}

std::vector<ManifoldPanel> figure_panels(const StudyResult& result,
                                         const ViewpointTable& viewpoints) {
  std::vector<ManifoldPanel> panels;
  for (const AffordanceManifolds& affordance : result.affordances) {
    ManifoldPanel panel;
    panel.title = affordance.affordance;
    for (std::size_t k = 0; k < affordance.viewpoints.size(); ++k) {
      const Viewpoint& viewpoint = viewpoints.viewpoints[affordance.viewpoints[k]];
      panel.viewpoints.push_back({viewpoint.elevation, viewpoint.azimuth,
                                  affordance.clustering.rank_of[k], affordance.values[k]});
    }
    for (const Manifold& manifold : affordance.clustering.manifolds) {
      panel.manifolds.push_back({manifold.rank, manifold.value});
    }
    panels.push_back(std::move(panel));
  }
  return panels;
}

int run_study_analyze(const StudyAnalyzeOptions& options) {
  const StudyConfig config = config_of(options);
  const ViewpointTable viewpoints = read_viewpoints(options.viewpoints);
  const TrialTable trials = read_trials(options.trials, viewpoints);
  const StudyResult result = analyze_study(trials, viewpoints, config);
  write_json(result_json(result, config, trials, viewpoints), options.out);

  spdlog::info("{} trials, {} subjects used, {} outliers rejected", trials.trials.size(),
               result.subjects_used.size(), result.outliers.size());
  for (const AffordanceManifolds& affordance : result.affordances) {
    std::string ranked;
    for (const Manifold& manifold : affordance.clustering.manifolds) {
      ranked +=
          fmt::format(" M{} {:.2f} ({})", manifold.rank, manifold.value, manifold.members.size());
    }
    spdlog::info("{}: {} manifolds at cutoff {}:{}", affordance.affordance,
                 affordance.clustering.manifolds.size(), affordance.cutoff, ranked);
    if (!affordance.unobserved.empty()) {
      spdlog::warn("{}: {} viewpoints have no trials left and are not clustered",
                   affordance.affordance, affordance.unobserved.size());
    }
  }
  if (!options.figure.empty()) {
    ManifoldFigureConfig figure;
    figure.title = "Viewpoint manifolds: " + options.trials;
    write_text(render_manifold_figure(figure_panels(result, viewpoints), figure), options.figure);
    spdlog::info("wrote {}", options.figure);
  }
  return 0;
}

}  // namespace

void add_study_analyze(CLI::App& study_command, CommandList& commands) {
  auto options = std::make_shared<StudyAnalyzeOptions>();
  CLI::App* command =
      study_command.add_subcommand("analyze", "score trials, cluster ranked viewpoint manifolds");
  command->add_option("--trials", options->trials, "trials CSV")->required();
  command->add_option("--viewpoints", options->viewpoints, "viewpoints CSV")->required();
  command->add_option("--cutoff", options->cutoff, "inconsistency cutoff")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_option("--depth", options->depth, "inconsistency depth")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--exclude", options->excluded, "subjects to leave out, comma separated")
      ->delimiter(',');
  command->add_option("--affordance-cutoff", options->affordance_cutoffs,
                      "NAME=CUTOFF: another cutoff for one affordance (repeatable)");
  command->add_option("--out", options->out, "manifolds JSON (default: stdout)");
  command->add_option("--figure", options->figure, "manifold figure (SVG)");
  commands.push_back({command, [options] { return run_study_analyze(*options); }});
}

}  // namespace tava::cli
