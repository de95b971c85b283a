// Shared helpers for the scenario tests: a small valid scenario with known line numbers, and
// checks on the InputError a bad variant of it raises.
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tava/core/error.hpp"
#include "tava/scenario/scenario.hpp"

namespace tava::testing_support {

// Every line number below is referred to by the tests; change them together.
inline const std::string kValidScenario =
    "name: test\n"                                                                        // 1
    "map:\n"                                                                              // 2
    "  bounds: {min: [0, 0, -0.1], max: [4, 3, 2]}\n"                                     // 3
    "  resolution: 0.1\n"                                                                 // 4
    "  visibility: {rays: 32, max_range: 6.0}\n"                                          // 5
    "  objects:\n"                                                                        // 6
    "    - {name: floor, ground: {height: 0.0}}\n"                                        // 7
    "    - name: column\n"                                                                // 8
    "      box: {center: [2, 1.5, 1], size: [0.4, 0.4, 2], yaw_deg: 90}\n"                // 9
    "      colour: \"#1f5fd0\"\n"                                                         // 10
    "      tether_contact: true\n"                                                        // 11
    "    - {name: bin, cylinder: {base: [1, 1, 0], radius: 0.2, height: 0.6}}\n"          // 12
    "    - {name: ball, sphere: {center: [3, 2, 0.5], radius: 0.3}}\n"                    // 13
    "ugv:\n"                                                                              // 14
    "  position: [0.5, 1.5, 0]\n"                                                         // 15
    "  yaw_deg: 90\n"                                                                     // 16
    "  reel_offset: [-0.2, 0, 0.45]\n"                                                    // 17
    "uav:\n"                                                                              // 18
    "  radius: 0.25\n"                                                                    // 19
    "  max_tether_length: 8\n"                                                            // 20
    "tasks:\n"                                                                            // 21
    "  - {name: reach, affordance: reachability, point: [3, 1, 0.5], heading_deg: 45}\n"  // 22
    "  - {name: pass, affordance: passability, point: [1, 2, 0.5]}\n";                    // 23

// The valid scenario with line `line` (1-based) replaced by `replacement` (without newline).
inline std::string with_line(int line, const std::string& replacement) {
  std::istringstream input(kValidScenario);
  std::string text;
  std::string current;
  for (int number = 1; std::getline(input, current); ++number) {
    text += (number == line ? replacement : current) + "\n";
  }
  return text;
}

// Runs `action`, which must throw InputError whose what() starts with "SOURCE:LINE: " and
// contains every one of `fragments`.
template <typename Action>
::testing::AssertionResult raises_input_error(Action action, const std::string& source, int line,
                                              const std::vector<std::string>& fragments) {
  try {
    action();
  } catch (const InputError& error) {
    const std::string what = error.what();
    const std::string prefix = source + ":" + std::to_string(line) + ": ";
    if (what.rfind(prefix, 0) != 0) {
      return ::testing::AssertionFailure() << "expected prefix '" << prefix << "' in: " << what;
    }
    for (const std::string& fragment : fragments) {
      if (what.find(fragment) == std::string::npos) {
        return ::testing::AssertionFailure() << "expected '" << fragment << "' in: " << what;
      }
    }
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no InputError was thrown";
}

inline ::testing::AssertionResult rejects(const std::string& text, int line,
                                          const std::vector<std::string>& fragments) {
  return raises_input_error([&] { parse_scenario(text, "test.yaml"); }, "test.yaml", line,
                            fragments);
}

}  // namespace tava::testing_support
