// scenarios/iros-column.yaml, loaded once for the tether tests: a cardboard shaft in a closed
// volume, the setting of the tether-contact experiments.
#pragma once

#include <string>
#include <utility>

#include "tava/core/types.hpp"
#include "tava/map/voxel_map.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava::test_support {

// The shaft spans [kShaftLow, kShaftHigh] in x and y; the volume is kTop high.
inline constexpr double kShaftLow = 1.485;
inline constexpr double kShaftHigh = 1.815;
inline constexpr double kTop = 2.97;

struct IrosColumn {
  Scenario scenario;
  VoxelMap map;
  Vec3 reel;
};

inline const IrosColumn& iros_column() {
  static const IrosColumn loaded = [] {
    Scenario scenario = load_scenario(std::string(TAVA_SOURCE_DIR) + "/scenarios/iros-column.yaml");
    VoxelMap map = build_map(scenario);
    const Vec3 reel = scenario.ugv.reel_position();
    return IrosColumn{std::move(scenario), std::move(map), reel};
  }();
  return loaded;
}

}  // namespace tava::test_support
