#include "tava/core/angles.hpp"

#include <cmath>

namespace tava {

double wrap_angle(double radians) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(radians, kTwoPi);  // in [-pi, pi]
  if (wrapped <= -std::numbers::pi) {
    wrapped += kTwoPi;
  }
  return wrapped;
}

double angle_difference(double to, double from) { return wrap_angle(to - from); }

double unwrap_angle(double reference, double wrapped) {
  return reference + angle_difference(wrapped, reference);
}

}  // namespace tava
