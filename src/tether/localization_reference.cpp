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

TetherCoordinates two_ended_chord_numerical(const TetherCoordinates& sensed,
                                            double catenary_parameter) {
  constexpr int kSteps = 20000;
  // Walking back from the UAV along the arc, the tangent's angle phi falls at the catenary's
  // curvature, d phi / ds = cos^2(phi) / a; the displacement is the tangent times ds. RK4 on
  // (phi, x, y).
  struct State {
    double angle;
    double across;
    double up;
  };
  const auto rate = [catenary_parameter](const State& state) {
    const double cosine = std::cos(state.angle);
    return State{-cosine * cosine / catenary_parameter, -cosine, -std::sin(state.angle)};
  };
  const auto advance = [](const State& state, const State& change, double step) {
    return State{state.angle + change.angle * step, state.across + change.across * step,
                 state.up + change.up * step};
  };
  const double step = sensed.length / kSteps;
  State state{sensed.elevation, 0.0, 0.0};
  for (int n = 0; n < kSteps; ++n) {
    const State k1 = rate(state);
    const State k2 = rate(advance(state, k1, step / 2.0));
    const State k3 = rate(advance(state, k2, step / 2.0));
    const State k4 = rate(advance(state, k3, step));
    state.angle += step / 6.0 * (k1.angle + 2.0 * k2.angle + 2.0 * k3.angle + k4.angle);
    state.across += step / 6.0 * (k1.across + 2.0 * k2.across + 2.0 * k3.across + k4.across);
    state.up += step / 6.0 * (k1.up + 2.0 * k2.up + 2.0 * k3.up + k4.up);
  }
  // The walk ended at the anchor: the chord from there to the UAV is its reverse.
  const double across = -state.across;
  const double up = -state.up;
  return {std::hypot(across, up), std::atan2(up, across), sensed.azimuth};
}

}  // namespace tava::reference
