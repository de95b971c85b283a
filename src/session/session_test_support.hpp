// The shipped indoor mock-up with its planner set up once, for the session's tests.
#pragma once

#include <string>

#include "tava/session/loaded_map.hpp"
#include "tava/session/planning_setup.hpp"

namespace tava::test_support {

inline const PlanningSetup& indoor_setup() {
  static const LoadedMap loaded =
      load_map(std::string(TAVA_SOURCE_DIR) + "/scenarios/indoor-mockup.yaml");
  static const PlanningSetup setup(loaded);
  return setup;
}

}  // namespace tava::test_support
