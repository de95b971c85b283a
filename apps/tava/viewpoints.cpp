// `tava viewpoints --scenario S --task T --out F.json [--figure F.svg]`: the reward of views
// of a task over the map, from the scenario's viewpoint study, and the ranked candidates.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>

#include "cli_common.hpp"
#include "tava/core/angles.hpp"
#include "tava/core/error.hpp"
#include "tava/map/distance_field.hpp"
#include "tava/map/inflation.hpp"
#include "tava/session/task_views.hpp"
#include "tava/viewpoint/quality_map.hpp"
#include "tava/viewpoint/study.hpp"

namespace tava::cli {
namespace {

struct ViewpointsOptions {
  std::string scenario;
  std::string task;
  std::string out;
  std::string figure;
  std::size_t limit = 100;
};

void write_figure(const LoadedMap& loaded, const QualityMap& quality, const TaskSpec& task,
                  const std::string& path) {
  const ViewpointCandidate& best = quality.candidates.front();
  MapMarkers markers = markers_of(loaded.scenario);
  markers.tasks.push_back({fmt::format("best view (M{}, {:.2f})", best.manifold_rank, best.reward),
                           best.position, task.heading});
  // The colour bar's label stays short; the task goes into the title.
  const std::string title =
      fmt::format("{}, task {} ({})", loaded.scenario.name, task.name, task.affordance);
  write_text(render_field_slice(loaded.map, quality.reward, best.position.z(), "viewpoint reward",
                                markers, {960.0, title}),
             path);
}

int run_viewpoints(const ViewpointsOptions& options) {
  const LoadedMap loaded = load_map(options.scenario);
  const TaskSpec& task = find_task_or_fail(loaded.scenario, options.task);
  auto start = std::chrono::steady_clock::now();
  const QualityModel model = quality_model_for(loaded.scenario, task);
  const double study_ms = milliseconds_since(start);

  start = std::chrono::steady_clock::now();
  const InflatedMask inflated =
      inflate_obstacles(loaded.map, compute_distance_field(loaded.map), loaded.scenario.uav.radius);
  const double inflation_ms = milliseconds_since(start);
  start = std::chrono::steady_clock::now();
  const QualityConfig config;
  const QualityMap quality = compute_quality_map(loaded.map, inflated, task.frame(), model, config);
  const double quality_ms = milliseconds_since(start);
  if (quality.candidates.empty()) {
    throw InfeasibleError(
        fmt::format("no free voxel {:.2f}-{:.2f} m from task '{}' sees it ({} blocked, {} hidden)",
                    config.min_distance_ratio * model.study_radius,
                    config.max_distance_ratio * model.study_radius, task.name,
                    quality.rejections.blocked, quality.rejections.no_line_of_sight));
  }

  nlohmann::json viewpoints = nlohmann::json::array();
  for (const ViewpointReward& viewpoint : model.viewpoints) {
    viewpoints.push_back({{"id", viewpoint.id},
                          {"direction", json_of(viewpoint.direction)},
                          {"manifold", viewpoint.manifold_rank},
                          {"value", viewpoint.manifold_value},
                          {"reward", viewpoint.reward}});
  }
  nlohmann::json candidates = nlohmann::json::array();
  for (std::size_t n = 0; n < std::min(options.limit, quality.candidates.size()); ++n) {
    const ViewpointCandidate& candidate = quality.candidates[n];
    candidates.push_back(
        {{"position", json_of(candidate.position)},
         {"voxel", {candidate.voxel.x(), candidate.voxel.y(), candidate.voxel.z()}},
         {"reward", candidate.reward},
         {"manifold", candidate.manifold_rank},
         {"viewpoint", candidate.viewpoint_id},
         {"distance_m", candidate.distance_to_task}});
  }
  const nlohmann::json result = {{"scenario", loaded.scenario.name},
                                 {"task",
                                  {{"name", task.name},
                                   {"affordance", task.affordance},
                                   {"point", json_of(task.point)},
                                   {"heading_deg", rad_to_deg(task.heading)}}},
                                 {"study",
                                  {{"viewpoints_file", loaded.scenario.viewpoint_study->viewpoints},
                                   {"trials_file", loaded.scenario.viewpoint_study->trials},
                                   {"study_radius_m", model.study_radius},
                                   {"viewpoints", viewpoints}}},
                                 {"band_m",
                                  {config.min_distance_ratio * model.study_radius,
                                   config.max_distance_ratio * model.study_radius}},
                                 {"uav_radius", loaded.scenario.uav.radius},
                                 {"candidate_count", quality.candidates.size()},
                                 {"candidates", candidates},
                                 {"rejections",
                                  {{"outside_band", quality.rejections.outside_band},
                                   {"below_ground", quality.rejections.below_ground},
                                   {"blocked", quality.rejections.blocked},
                                   {"no_line_of_sight", quality.rejections.no_line_of_sight}}},
                                 {"timings_ms",
                                  {{"load_scenario", loaded.load_ms},
                                   {"build_map", loaded.build_ms},
                                   {"study", study_ms},
                                   {"inflation", inflation_ms},
                                   {"quality_map", quality_ms}}}};
  write_json(result, options.out);
  if (!options.figure.empty()) write_figure(loaded, quality, task, options.figure);

  const ViewpointCandidate& best = quality.candidates.front();
  spdlog::info(
      "{} ({}): {} candidate voxels; best at ({:.2f}, {:.2f}, {:.2f}), reward {:.2f}, "
      "manifold M{} (viewpoint {}), {:.2f} m from the task",
      task.name, task.affordance, quality.candidates.size(), best.position.x(), best.position.y(),
      best.position.z(), best.reward, best.manifold_rank, best.viewpoint_id, best.distance_to_task);
  return 0;
}

}  // namespace

void add_viewpoints(CLI::App& app, CommandList& commands) {
  auto options = std::make_shared<ViewpointsOptions>();
  CLI::App* command =
      app.add_subcommand("viewpoints", "rank the views of a task by the study's manifolds");
  command->add_option("--scenario", options->scenario, "scenario file (YAML)")->required();
  command->add_option("--task", options->task, "task name from the scenario")->required();
  command->add_option("--out", options->out, "JSON result file (default: stdout)");
  command->add_option("--figure", options->figure, "SVG picture of the reward around the task");
  command->add_option("--limit", options->limit, "candidates written to the JSON (best first)")
      ->check(CLI::PositiveNumber);
  commands.push_back({command, [options] { return run_viewpoints(*options); }});
}

}  // namespace tava::cli
