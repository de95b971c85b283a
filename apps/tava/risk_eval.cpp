// `tava risk eval --scenario S --path P.txt [--out F.json]`: the formal risk of a given path
// ([Xiao2019phd: Eq 3.7]), state by state and element by element, as the planner values its own
// paths: the path checked as `tava fly` checks it, its tether contacts planned as `tava tether
// contacts` plans them, each waypoint's quantities from the scenario's fields.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <string>

#include "cli_common.hpp"
#include "contact_events.hpp"
#include "path_check.hpp"
#include "tava/core/error.hpp"
#include "tava/io/path_file.hpp"
#include "tava/plan/task_planner.hpp"
#include "tava/risk/risk_evaluator.hpp"
#include "tava/session/planning_setup.hpp"
#include "tava/tether/contact_planner.hpp"

namespace tava::cli {

void add_risk_eval(CLI::App& risk_command, CommandList& commands);

namespace {

using RiskEvalOptions = WaypointPathOptions;

nlohmann::json states_json(const std::vector<std::string>& names, const PathFile& path,
                           const std::vector<RiskState>& states, const PathRisk& risk) {
  nlohmann::json result = nlohmann::json::array();
  for (std::size_t index = 0; index < states.size(); ++index) {
    const RiskState& state = states[index];
    const StateRisk& state_risk = risk.states[index];
    nlohmann::json elements = nlohmann::json::object();
    for (std::size_t k = 0; k < names.size(); ++k) {
      elements[names[k]] = state_risk.element_risk[k];
    }
    // +inf (no obstacle or wall in range) is written as null.
    result.push_back({{"index", index},
                      {"line", path.lines[index]},
                      {"position", json_of(state.position)},
                      {"clearance", state.clearance},
                      {"visibility", state.visibility},
                      {"tether_length", state.tether_length},
                      {"contact_count", state.contact_count},
                      {"anchor_elevation", state.anchor_elevation},
                      {"exposure", state.exposure},
                      {"element_risk", elements},
                      {"state_risk", state_risk.state_risk}});
  }
  return result;
}

nlohmann::json contacts_json(const LoadedMap& loaded, const PathFile& path,
                             const ContactPlan& plan) {
  return {{"max_contacts", plan.max_contact_count},
          {"events", contact_events_json(loaded.map, path.lines, plan)}};
}

int run_risk_eval(const RiskEvalOptions& options) {
  const auto clock = std::chrono::steady_clock::now();
  const LoadedMap loaded = load_map(options.scenario);
  // The file first: a malformed path fails before the fields are computed.
  auto step = std::chrono::steady_clock::now();
  const PathFile path = read_path(options.path);
  const double read_ms = milliseconds_since(step);
  const PlanningSetup setup(loaded);
  step = std::chrono::steady_clock::now();
  check_path(loaded, setup.inflated(), path, options.path);
  const double check_ms = milliseconds_since(step);

  step = std::chrono::steady_clock::now();
  ContactPlannerConfig config;
  config.max_contacts = options.max_contacts;
  config.max_tether_length = loaded.scenario.uav.max_tether_length;
  const ContactPlanAttempt attempt =
      try_plan_contacts(loaded.map, loaded.scenario.ugv.reel_position(), path.waypoints, config);
  const ContactPlan& plan = attempt.plan;
  const double contacts_ms = milliseconds_since(step);

  step = std::chrono::steady_clock::now();
  const PlanningWorld world = setup.world();
  const std::vector<RiskState> states = risk_states_of(world, plan);
  const RiskModel& model = setup.risk_model();
  const PathRisk risk = evaluate_path_risk(model, states);
  const double risk_ms = milliseconds_since(step);
  const std::vector<std::string> names = model.element_names();

  // An infeasible path has no risk; its states up to the failure are still reported.
  const bool feasible = !attempt.failure;
  const nlohmann::json result = {
      {"scenario", loaded.scenario.name},
      {"path_file", options.path},
      {"feasible", feasible},
      {"failure", failure_json(attempt, options.path, path.lines)},
      {"risk", feasible ? nlohmann::json(risk.risk) : nullptr},
      {"log_survival", feasible ? nlohmann::json(risk.log_survival) : nullptr},
      {"element_names", names},
      {"states", states_json(names, path, states, risk)},
      {"contacts", contacts_json(loaded, path, plan)},
      {"timings_ms",
       {{"load", loaded.load_ms},
        {"build", loaded.build_ms},
        {"read_path", read_ms},
        {"fields", setup.fields_ms()},
        {"check_path", check_ms},
        {"plan_contacts", contacts_ms},
        {"risk", risk_ms},
        {"total", milliseconds_since(clock)}}}};
  write_json(result, options.out);
  if (const std::optional<std::string> failure =
          failure_message(attempt, options.path, path.lines)) {
    throw InfeasibleError(*failure);
  }
  std::size_t riskiest = 0;
  for (std::size_t n = 1; n < risk.states.size(); ++n) {
    if (risk.states[n].state_risk > risk.states[riskiest].state_risk) riskiest = n;
  }
  spdlog::info(
      "{}: risk {:.4f} over {} states; riskiest state {} (line {}) at {:.4f}; {} contacts at "
      "most",
      options.path, risk.risk, states.size(), riskiest, path.lines[riskiest],
      risk.states[riskiest].state_risk, plan.max_contact_count);
  return 0;
}

}  // namespace

void add_risk_eval(CLI::App& risk_command, CommandList& commands) {
  auto options = std::make_shared<RiskEvalOptions>();
  CLI::App* command = risk_command.add_subcommand(
      "eval", "the formal risk of a waypoint path, per state and per element");
  add_waypoint_path_options(*command, *options);
  commands.push_back({command, [options] { return run_risk_eval(*options); }});
}

}  // namespace tava::cli
