// Helpers for the study tests (header only): tables from CSV text, and the message of the
// InputError a call throws.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "tava/core/error.hpp"
#include "tava/io/csv.hpp"
#include "tava/viewpoint/study_data.hpp"

namespace tava::test_support {

// Five viewpoints, one per group, on a 1.5 m hemisphere.
inline constexpr const char* kFiveViewpoints =
    "id,group,radius_m,elevation_deg,azimuth_deg\n"
    "f,front,1.5,20,0\n"
    "l,left,1.5,20,90\n"
    "b,back,1.5,20,180\n"
    "r,right,1.5,20,-90\n"
    "t,top,1.5,70,0\n";

inline ViewpointTable viewpoints_from(const std::string& text,
                                      const std::string& source = "viewpoints.csv") {
  return parse_viewpoints(parse_csv(text, source));
}

inline TrialTable trials_from(const std::string& text, const ViewpointTable& viewpoints,
                              const std::string& source = "trials.csv") {
  return parse_trials(parse_csv(text, source), viewpoints);
}

// The message of the InputError that `call` throws, or a test failure.
template <typename Call>
std::string input_error_of(Call call) {
  try {
    call();
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

}  // namespace tava::test_support
