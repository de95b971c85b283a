// Tether-based localization: straight-tether and catenary models ([Xiao2018loc: tether-based
// localization]).
//
// Sensors: the reel's encoder gives the tether's arc length; an angle sensor at the UAV gives
// the tether's elevation and azimuth at the UAV end (tangent to the tether there). With a
// sagging tether that tangent is steeper than the chord from the anchor to the UAV, so the
// straight model places the UAV too high. Two catenary models correct it:
// - the paper's half-catenary, with its vertex at the anchor, needs no tension: it corrects
//   the elevation from the sensed one alone and the chord from the arc,
//   theta_r = atan((sec theta_s - 1) / asinh(tan theta_s)) and
//   L_chord = L_arc sqrt(asinh^2(tan theta_s) + (sec theta_s - 1)^2) / tan theta_s;
// - the two-ended catenary leaves the anchor at whatever angle the tension gives: with the
//   catenary parameter a = H / (rho g) from the free-body tension (tava/tether/tension.hpp),
//   the arc length and the tangent at the UAV fix the curve. With u the tangent parameter
//   (slope sinh u), u_uav = asinh(tan theta_s) and sinh u_anchor = tan theta_s - L_arc / a,
//   the chord is D = a (u_uav - u_anchor) across and h = a (cosh u_uav - cosh u_anchor) up.
//   A UAV well above its anchor hangs on the rising branch, where the half-catenary
//   over-corrects (docs/architecture.md, "Tether-based localization").
// The azimuth is not corrected by either.
#pragma once

#include <limits>

#include "tava/core/tether_coordinates.hpp"
#include "tava/tether/contact_stack.hpp"

namespace tava {

enum class LocalizationModel {
  kStraight,          // the tether is a straight line: chord = arc, chord angles = sensed angles
  kCatenary,          // the free segment is a half-catenary with its vertex at the active anchor
  kTwoEndedCatenary,  // a catenary through the anchor and the UAV, parameter from the tension
};

// The parameter a of a weightless tether, or of a tension not known: the two-ended model then
// reads the tether as straight.
inline constexpr double kStraightCatenary = std::numeric_limits<double>::infinity();

// What the tether sensors report, all at the UAV end.
struct TetherReading {
  double arc_length = 0.0;  // tether paid out from the reel (encoder), metres
  double elevation = 0.0;   // tangent elevation at the UAV, up from horizontal, radians
  double azimuth = 0.0;     // tangent azimuth at the UAV, world frame, radians
  // a = H / (rho g) of the free segment, metres, from the tension estimate; only the
  // two-ended model reads it.
  double catenary_parameter = kStraightCatenary;
};

// theta_r from theta_s. Odd in theta_s (a UAV below its anchor is mirrored), 0 at 0, and
// continuous up to +-pi/2 where it returns +-pi/2; NaN outside [-pi/2, pi/2] or for NaN.
double catenary_chord_elevation(double sensed_elevation);
// L_chord / L_arc for a sensed elevation; 1 at 0 and at +-pi/2.
double catenary_chord_ratio(double sensed_elevation);
// The inverse of catenary_chord_elevation: the sensed elevation that a chord elevation
// produces (Newton's method on the monotonic map).
double catenary_sensed_elevation(double chord_elevation);

// The chord (L, theta, phi) of the free segment from its arc length and sensed angles. A
// sensed elevation beyond +-pi/2 (sensor noise at the zenith) is read as the same direction,
// (+-pi - theta, phi + pi), as to_cartesian reads it; the result's angles are in range.
// `catenary_parameter` (a > 0, metres; +inf: straight) is read by the two-ended model only; a
// non-positive or NaN one gives NaN coordinates there.
TetherCoordinates chord_of_free_segment(const TetherCoordinates& sensed, LocalizationModel model,
                                        double catenary_parameter = kStraightCatenary);
// The inverse: the arc length and sensed angles a chord produces (for commanding positions,
// since the encoder measures arc length, [Xiao2018loc: the catenary model] Eq 5.18).
TetherCoordinates sensed_of_free_segment(const TetherCoordinates& chord, LocalizationModel model,
                                         double catenary_parameter = kStraightCatenary);

// How far the free length (arc length minus the static length) may fall below zero before a
// reading counts as contradicting the stack, metres: about three encoder ticks (one tick is
// 2.85 mm, [Fotokite: the SDK interface]), so encoder noise with the UAV at its anchor does not
// hold it.
inline constexpr double kFreeLengthTolerance = 0.01;

// The UAV's position from a reading, in the world frame: the static length is subtracted from
// the arc length, the remainder is the free segment, whose chord is laid off from the stack's
// active anchor (the two-ended model with the reading's catenary parameter). A free length in
// [-tolerance, 0) counts as 0 (the UAV at its anchor). Returns NaN coordinates when the reading is
// not finite or the free length is negative beyond `tolerance` (the caller must hold position
// then).
Vec3 localize(const ContactStack& stack, const TetherReading& reading, LocalizationModel model,
              double tolerance = kFreeLengthTolerance);

}  // namespace tava
