#include "tava/core/catenary.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace tava {

namespace {

CatenarySpan straight_span(double horizontal_span, double rise) {
  CatenarySpan span;
  span.horizontal_span = horizontal_span;
  span.rise = rise;
  span.arc_length = std::hypot(horizontal_span, rise);
  span.far_elevation =
      (horizontal_span == 0.0 && rise == 0.0) ? 0.0 : std::atan2(rise, horizontal_span);
  if (horizontal_span > 0.0) {
    span.far_slope = rise / horizontal_span;
  } else if (rise != 0.0) {
    span.far_slope = std::copysign(std::numeric_limits<double>::infinity(), rise);
  }
  return span;
}

}  // namespace

double catenary_parameter(double horizontal_tension, double density) {
  if (!(horizontal_tension > 0.0) || !(density >= 0.0)) {
    throw std::invalid_argument(
        "catenary_parameter: the tension must be positive and the density zero or more");
  }
  if (density == 0.0) {
    return std::numeric_limits<double>::infinity();
  }
  return horizontal_tension / (density * kStandardGravity);
}

CatenarySpan catenary_span(double horizontal_span, double rise, double catenary_parameter) {
  if (!std::isfinite(horizontal_span) || !std::isfinite(rise) || horizontal_span < 0.0) {
    throw std::invalid_argument("catenary_span: the span must be finite and not negative");
  }
  if (!(catenary_parameter > 0.0)) {
    throw std::invalid_argument("catenary_span: the catenary parameter must be positive");
  }
  const double a = catenary_parameter;
  // A vertical tether hangs straight, and so does a weightless one (a = inf).
  if (horizontal_span == 0.0 || std::isinf(a)) {
    return straight_span(horizontal_span, rise);
  }
  CatenarySpan span;
  span.horizontal_span = horizontal_span;
  span.rise = rise;
  // 2a sinh(D/2a): the arc of a level span of width D. It overflows to +inf for D/a beyond
  // about 1420; then the arc is +inf, the vertex sits mid-span and the far end is vertical,
  // which is what the finite formulas tend to, without an inf - inf anywhere.
  const double level_arc = 2.0 * a * std::sinh(horizontal_span / (2.0 * a));
  span.vertex = 0.5 * horizontal_span - a * std::asinh(rise / level_arc);
  span.arc_length = std::hypot(rise, level_arc);
  span.far_slope = std::sinh((horizontal_span - span.vertex) / a);
  span.far_elevation = std::atan(span.far_slope);
  return span;
}

CatenarySpan catenary_span(const Vec3& near_end, const Vec3& far_end, double catenary_parameter) {
  const Vec3 offset = far_end - near_end;
  return catenary_span(std::hypot(offset.x(), offset.y()), offset.z(), catenary_parameter);
}

}  // namespace tava
