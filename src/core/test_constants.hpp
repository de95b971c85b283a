// Constants the tests of several modules write their expectations in.
#pragma once

#include <limits>
#include <numbers>

namespace tava::test_support {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kHalfPi = std::numbers::pi / 2.0;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace tava::test_support
