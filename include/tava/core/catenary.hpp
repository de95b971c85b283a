// A tether segment hanging as a catenary through its two ends: the simulator's tether physics and
// the two-ended localization model (tava/tether/localization.hpp) both use it.
//
// The curve lies in the vertical plane through both ends. With the near end at (0, 0), the far
// end at (D, h) (D >= 0 the horizontal span, h the rise) and catenary parameter a = H/(rho g)
// (H the horizontal tension, rho g the weight per metre), it is
//   y(x) = a cosh((x - x0)/a) - a cosh(x0/a),   x0 = D/2 - a asinh(h / (2a sinh(D/2a))),
// whose arc length is sqrt(h^2 + (2a sinh(D/2a))^2) and whose slope at the far end is
// sinh((D - x0)/a). The vertex x0 may lie outside [0, D] (an end below the other hangs on
// the rising branch).
#pragma once

#include "tava/core/types.hpp"

namespace tava {

inline constexpr double kStandardGravity = 9.80665;  // m/s^2

struct CatenarySpan {
  double horizontal_span = 0.0;  // D, metres
  double rise = 0.0;             // h: far end above the near end, metres
  double vertex = 0.0;           // x0: horizontal distance from the near end to the lowest
                                 // point of the curve; 0 for a straight span
  double arc_length = 0.0;       // metres; +infinity when the sag would need more than a double
  double far_slope = 0.0;        // dy/dx at the far end (tan of far_elevation); may be +-inf
  double far_elevation = 0.0;    // tangent elevation at the far end, up from horizontal, rad
};

// The span for horizontal distance D >= 0, rise h and parameter a > 0 (+infinity: a weightless,
// straight tether). D = 0 is a vertical, straight tether (elevation +-pi/2, or 0 when h = 0
// too). Never NaN for finite inputs: where sinh overflows, the arc is +infinity and the far
// elevation +-pi/2. Throws std::invalid_argument on a negative D, a non-positive or NaN a, or
// non-finite D or h.
CatenarySpan catenary_span(double horizontal_span, double rise, double catenary_parameter);

// The span from `near_end` to `far_end` (world frame, z up).
CatenarySpan catenary_span(const Vec3& near_end, const Vec3& far_end, double catenary_parameter);

// a = H / (rho g) for a horizontal tension H (N) and a density rho (kg/m); +infinity when the
// tether weighs nothing.
double catenary_parameter(double horizontal_tension, double density);

}  // namespace tava
