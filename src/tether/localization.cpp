#include "tava/tether/localization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "tava/core/angles.hpp"
#include "tava/core/catenary.hpp"

namespace tava {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Below this sensed elevation theta_r = theta_s / 2 to double precision (the next term is
// theta_s^3 / 12), and s^2 in the closed form would underflow for far smaller angles.
constexpr double kSmallSensedElevation = 1e-8;
// Newton's method on the inverse stops when a step changes ln(u) by less than this...
constexpr double kNewtonStepTolerance = 1e-15;
// ...or after this many steps (it converges in about six: the function is convex).
constexpr int kNewtonMaxSteps = 60;

// The half-catenary with its vertex at the anchor, in units of its parameter a, is
// y = cosh(x) - 1. At the UAV end x = u = asinh(tan theta_s), so the end is at
// (u, sec theta_s - 1) and the arc length is tan theta_s. Both angle functions below use
// c * u and 1 - c = s^2 / (1 + c) (everything multiplied by c = cos theta_s), which stay finite
// up to the zenith and avoid cancelling 1 - c near the horizontal.
struct ScaledEnd {
  double horizontal = 0.0;  // c * u
  double vertical = 0.0;    // c * (sec theta_s - 1) = s^2 / (1 + c)
};

ScaledEnd scaled_end(double magnitude) {
  const double s = std::sin(magnitude);
  const double c = std::cos(magnitude);
  // c > 0 for every double below pi/2 (cos of the double nearest pi/2 is 6e-17).
  return {c > 0.0 ? c * std::asinh(s / c) : 0.0, s * s / (1.0 + c)};
}

bool elevation_in_range(double elevation) { return std::abs(elevation) <= kHalfPi; }

// The same direction as (elevation, azimuth), with the elevation in [-pi/2, pi/2].
TetherCoordinates normalized_direction(const TetherCoordinates& tether) {
  TetherCoordinates result = tether;
  const double elevation = wrap_angle(tether.elevation);
  if (elevation > kHalfPi) {
    result.elevation = std::numbers::pi - elevation;
    result.azimuth = wrap_angle(tether.azimuth + std::numbers::pi);
  } else if (elevation < -kHalfPi) {
    result.elevation = -std::numbers::pi - elevation;
    result.azimuth = wrap_angle(tether.azimuth + std::numbers::pi);
  } else {
    result.elevation = elevation;
  }
  return result;
}

// Below this arc length over catenary parameter the two-ended catenary is straight to about
// this many radians, and the difference of the two tangent parameters would lose its digits.
constexpr double kStraightArcRatio = 1e-12;

// asinh(t) - asinh(s) for t > s, given t - s exactly: for t and s of one sign through
// asinh(t sqrt(1 + s^2) - s sqrt(1 + t^2)) with that difference written as
// (t - s)(t + s) / (t sqrt(1 + s^2) + s sqrt(1 + t^2)), so a taut tether (t close to s) keeps
// its digits; for opposite signs the two terms add and nothing cancels.
double asinh_difference(double t, double s, double t_minus_s) {
  const double root_t = std::sqrt(1.0 + t * t);
  const double root_s = std::sqrt(1.0 + s * s);
  if (t * s > 0.0) {
    return std::asinh(t_minus_s * (t + s) / (t * root_s + s * root_t));
  }
  return std::asinh(t * root_s - s * root_t);
}

// The chord of a free segment on a catenary of parameter a through the anchor and the UAV,
// from its arc length and its tangent at the UAV (in range); see the header for the forms.
// The rise is a (cosh u_uav - cosh u_anchor) written as a product, which keeps its digits
// when the two parameters are close.
TetherCoordinates two_ended_chord(const TetherCoordinates& sensed, double catenary_parameter) {
  const double arc_ratio = sensed.length / catenary_parameter;
  if (std::abs(sensed.elevation) >= kHalfPi || arc_ratio < kStraightArcRatio) {
    return sensed;  // vertical, weightless or very short: straight
  }
  const double uav_slope = std::tan(sensed.elevation);
  const double anchor_slope = uav_slope - arc_ratio;
  const double uav_parameter = std::asinh(uav_slope);
  const double anchor_parameter = std::asinh(anchor_slope);
  const double difference = asinh_difference(uav_slope, anchor_slope, arc_ratio);
  const double across = catenary_parameter * difference;
  const double up = 2.0 * catenary_parameter * std::sinh(0.5 * (uav_parameter + anchor_parameter)) *
                    std::sinh(0.5 * difference);
  return {std::hypot(across, up), std::atan2(up, across), sensed.azimuth};
}

// The arc length and tangent at the UAV of the catenary through the anchor and the chord's end.
TetherCoordinates two_ended_sensed(const TetherCoordinates& chord, double catenary_parameter) {
  const double across = chord.length * std::cos(chord.elevation);
  const double up = chord.length * std::sin(chord.elevation);
  if (!(across > 0.0)) {
    return chord;  // vertical: straight
  }
  const CatenarySpan span = catenary_span(across, up, catenary_parameter);
  return {span.arc_length, span.far_elevation, chord.azimuth};
}

}  // namespace

double catenary_chord_elevation(double sensed_elevation) {
  if (!elevation_in_range(sensed_elevation)) {
    return kNaN;  // also NaN itself
  }
  const double magnitude = std::abs(sensed_elevation);
  if (magnitude >= kHalfPi) {
    return sensed_elevation;  // hanging straight down or up: the tether is straight
  }
  if (magnitude < kSmallSensedElevation) {
    return sensed_elevation / 2.0;
  }
  const ScaledEnd end = scaled_end(magnitude);
  return std::copysign(std::atan2(end.vertical, end.horizontal), sensed_elevation);
}

double catenary_chord_ratio(double sensed_elevation) {
  if (!elevation_in_range(sensed_elevation)) {
    return kNaN;
  }
  const double magnitude = std::abs(sensed_elevation);
  if (magnitude >= kHalfPi || magnitude < kSmallSensedElevation) {
    return 1.0;  // 1 - theta^2 / 24 + ... at the horizontal
  }
  const ScaledEnd end = scaled_end(magnitude);
  // chord / arc = hypot(u, sec - 1) / tan, times c / c.
  return std::hypot(end.horizontal, end.vertical) / std::sin(magnitude);
}

double catenary_sensed_elevation(double chord_elevation) {
  if (!elevation_in_range(chord_elevation)) {
    return kNaN;
  }
  const double magnitude = std::abs(chord_elevation);
  if (magnitude >= kHalfPi) {
    return chord_elevation;
  }
  if (magnitude < kSmallSensedElevation / 2.0) {
    return 2.0 * chord_elevation;
  }
  // In terms of u = asinh(tan theta_s): tan theta_r = g(u) = (cosh u - 1) / u
  // = 2 sinh^2(u / 2) / u, increasing from 0 to infinity. Newton's method solves
  // F(v) = ln g(e^v) - ln tan theta_r = 0 in v = ln u, where F is increasing and convex
  // (F'(v) = u coth(u / 2) - 1 grows with u), so it converges from any start.
  const double log_target = std::log(std::tan(magnitude));
  double u = std::asinh(2.0 * std::tan(magnitude));  // exact to first order at both ends
  double log_u = std::log(u);
  for (int step = 0; step < kNewtonMaxSteps; ++step) {
    const double half_sinh = std::sinh(u / 2.0);
    const double value = std::log(2.0 * half_sinh * half_sinh / u) - log_target;
    const double slope = u / std::tanh(u / 2.0) - 1.0;
    const double change = value / slope;
    log_u -= change;
    u = std::exp(log_u);
    if (std::abs(change) < kNewtonStepTolerance) {
      break;
    }
  }
  // theta_s = atan(sinh u), the Gudermannian of u.
  return std::copysign(std::atan(std::sinh(u)), chord_elevation);
}

TetherCoordinates chord_of_free_segment(const TetherCoordinates& sensed, LocalizationModel model,
                                        double catenary_parameter) {
  if (!sensed.finite()) {
    return {kNaN, kNaN, kNaN};
  }
  const TetherCoordinates direction = normalized_direction(sensed);
  if (model == LocalizationModel::kStraight) {
    return direction;
  }
  if (model == LocalizationModel::kTwoEndedCatenary) {
    return catenary_parameter > 0.0 ? two_ended_chord(direction, catenary_parameter)
                                    : TetherCoordinates{kNaN, kNaN, kNaN};
  }
  return {direction.length * catenary_chord_ratio(direction.elevation),
          catenary_chord_elevation(direction.elevation), direction.azimuth};
}

TetherCoordinates sensed_of_free_segment(const TetherCoordinates& chord, LocalizationModel model,
                                         double catenary_parameter) {
  if (!chord.finite()) {
    return {kNaN, kNaN, kNaN};
  }
  const TetherCoordinates direction = normalized_direction(chord);
  if (model == LocalizationModel::kStraight) {
    return direction;
  }
  if (model == LocalizationModel::kTwoEndedCatenary) {
    return catenary_parameter > 0.0 ? two_ended_sensed(direction, catenary_parameter)
                                    : TetherCoordinates{kNaN, kNaN, kNaN};
  }
  const double sensed_elevation = catenary_sensed_elevation(direction.elevation);
  return {direction.length / catenary_chord_ratio(sensed_elevation), sensed_elevation,
          direction.azimuth};
}

Vec3 localize(const ContactStack& stack, const TetherReading& reading, LocalizationModel model,
              double tolerance) {
  Vec3 unknown = Vec3::Constant(kNaN);
  const TetherCoordinates sensed{reading.arc_length - stack.static_length(), reading.elevation,
                                 reading.azimuth};
  if (!sensed.finite() || sensed.length < -tolerance) {
    return unknown;
  }
  TetherCoordinates free = sensed;
  free.length = std::max(free.length, 0.0);
  return stack.active().point +
         to_cartesian(chord_of_free_segment(free, model, reading.catenary_parameter));
}

}  // namespace tava
