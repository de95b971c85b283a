// A shipped or inline scenario with its fields, tether clearance, wrap margin and risk model, built
// as `tava plan` builds them, for the planner's tests.
#pragma once

#include <string>
#include <utility>

#include "tava/map/distance_field.hpp"
#include "tava/map/inflation.hpp"
#include "tava/map/tether_margin.hpp"
#include "tava/map/visibility_field.hpp"
#include "tava/plan/task_planner.hpp"
#include "tava/risk/risk_model.hpp"
#include "tava/scenario/scenario.hpp"
#include "tava/tether/wrap_margin.hpp"

namespace tava::test_support {

struct ScenarioWorld {
  Scenario scenario;
  VoxelMap map;
  ScalarField distance;
  ScalarField visibility;
  InflatedMask free;
  TetherClearance clearance;
  WrapMargin wrap_margin;  // refers to `map`: a ScenarioWorld is not copied
  RiskModel model;

  explicit ScenarioWorld(const std::string& name)
      : ScenarioWorld(
            load_scenario(std::string(TAVA_SOURCE_DIR) + "/scenarios/" + name + ".yaml")) {}
  explicit ScenarioWorld(Scenario loaded)
      : scenario(std::move(loaded)),
        map(build_map(scenario)),
        distance(compute_distance_field(map)),
        visibility(compute_visibility_field(map, scenario.map.visibility)),
        free(inflate_obstacles(map, distance, scenario.uav.radius)),
        clearance(map, scenario.uav.tether_margin, {scenario.ugv.reel_position()}),
        wrap_margin(map, scenario.uav.wrap_margin, scenario.uav.approach_wrap_margin,
                    {scenario.ugv.reel_position()}),
        model(scenario.risk) {}
  ScenarioWorld(const ScenarioWorld&) = delete;
  ScenarioWorld& operator=(const ScenarioWorld&) = delete;

  PlanningWorld planning() const {
    return {map,
            free,
            distance,
            visibility,
            scenario.ugv.reel_position(),
            scenario.uav.radius,
            scenario.uav.max_tether_length,
            model.exposure_for_step(distance.geometry.resolution),
            &clearance,
            &wrap_margin,
            scenario.uav.edge_end_margin,
            scenario.uav.level_edge_contacts};
  }
  Vec3 hover_point() const {
    return scenario.ugv.reel_position() + Vec3(0, 0, scenario.uav.hover_height);
  }
};

}  // namespace tava::test_support
