// A shipped or inline scenario with its fields, tether clearance, wrap margin and risk model, built
// by the library's PlanningSetup as every front end builds them, for the planner's tests.
#pragma once

#include <string>
#include <utility>

#include "tava/plan/task_planner.hpp"
#include "tava/session/loaded_map.hpp"
#include "tava/session/planning_setup.hpp"

namespace tava::test_support {

struct ScenarioWorld {
  LoadedMap loaded;
  PlanningSetup setup;  // as every front end builds the planner
  const Scenario& scenario;
  const VoxelMap& map;
  const InflatedMask& free;
  const TetherClearance& clearance;
  const WrapMargin& wrap_margin;
  const RiskModel& model;

  explicit ScenarioWorld(const std::string& name)
      : ScenarioWorld(
            load_scenario(std::string(TAVA_SOURCE_DIR) + "/scenarios/" + name + ".yaml")) {}
  explicit ScenarioWorld(Scenario scenario_in)
      : loaded(load_map(std::move(scenario_in))),
        setup(loaded),
        scenario(loaded.scenario),
        map(loaded.map),
        free(setup.inflated()),
        clearance(setup.tether_clearance()),
        wrap_margin(setup.wrap_margin()),
        model(setup.risk_model()) {}
  ScenarioWorld(const ScenarioWorld&) = delete;
  ScenarioWorld& operator=(const ScenarioWorld&) = delete;

  PlanningWorld planning() const { return setup.world(); }
  Vec3 hover_point() const { return setup.default_start(); }
};

}  // namespace tava::test_support
