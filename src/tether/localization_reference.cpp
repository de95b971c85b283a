#include "tether/localization_reference.hpp"

#include <cmath>
#include <numbers>

namespace tava::reference {
namespace {

constexpr double kDifferenceStep = 1e-5;  // central-difference step on the curve, units of a
constexpr int kSimpsonIntervals = 4096;   // even
constexpr int kBisectionSteps = 200;      // far more than the 52 bits of x* need
constexpr double kStraightBelow = 1e-6;   // rad from 0 or the zenith: the segment is straight

double curve(double x) { return std::cosh(x) - 1.0; }

double slope(double x) {
  return (curve(x + kDifferenceStep) - curve(x - kDifferenceStep)) / (2.0 * kDifferenceStep);
}

double arc_length(double end) {
  const auto speed = [](double x) { return std::sqrt(1.0 + slope(x) * slope(x)); };
  const double step = end / kSimpsonIntervals;
  double sum = speed(0.0) + speed(end);
  for (int i = 1; i < kSimpsonIntervals; ++i) {
    sum += (i % 2 == 1 ? 4.0 : 2.0) * speed(i * step);
  }
  return sum * step / 3.0;
}

}  // namespace

TetherCoordinates catenary_chord_numerical(const TetherCoordinates& sensed) {
  const double magnitude = std::abs(sensed.elevation);
  if (magnitude < kStraightBelow || std::numbers::pi / 2.0 - magnitude < kStraightBelow) {
    return sensed;
  }
  const double tangent = std::tan(magnitude);
  double low = 0.0;
  double high = 1.0;
  while (slope(high) < tangent) {
    high *= 2.0;
  }
  for (int step = 0; step < kBisectionSteps; ++step) {
    const double middle = (low + high) / 2.0;
    (slope(middle) < tangent ? low : high) = middle;
  }
  const double end = (low + high) / 2.0;
  const double rise = curve(end);
  const double scale = sensed.length / arc_length(end);
  return {scale * std::hypot(end, rise), std::copysign(std::atan2(rise, end), sensed.elevation),
          sensed.azimuth};
}

}  // namespace tava::reference
