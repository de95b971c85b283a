// A slow, obviously correct half-catenary, for tests and benchmarks to compare the closed
// forms of localization.hpp against. Private to the tether module; not libtava's interface.
#pragma once

#include "tava/core/tether_coordinates.hpp"

namespace tava::reference {

// The chord of a free segment hanging as a half-catenary with its vertex at the anchor, found
// numerically: on the curve y = cosh(x) - 1 (the catenary in units of its parameter a) the end
// x* whose tangent, by central differences, has the sensed elevation is found by bisection;
// the arc length to x* is integrated by composite Simpson on sqrt(1 + y'^2) (y' again by
// central differences); the chord (x*, y(x*)) is then scaled so the arc has the sensed length.
// Odd in the elevation; the straight segment at 0 and at +-pi/2. Only the formulas of the
// curve itself are used, none of the closed forms under test.
TetherCoordinates catenary_chord_numerical(const TetherCoordinates& sensed);

// The chord of a free segment hanging as a catenary of parameter a (any vertex), from its arc
// length and its tangent at the UAV end: the curve is walked back from the UAV by RK4 on its
// curvature, d phi / ds = cos^2(phi) / a, for the arc length (20,000 steps). Shares nothing
// with the closed forms but that the curve is a catenary.
TetherCoordinates two_ended_chord_numerical(const TetherCoordinates& sensed,
                                            double catenary_parameter);

}  // namespace tava::reference
