#include "tava/core/catenary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "core/test_constants.hpp"
#include "tava/core/angles.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

using test_support::kPi;

// The slow reference: the vertex by bisection on y(D) = h, the arc as a fine polyline, the
// far slope by a central difference. It shares no formula with catenary_span beyond the
// curve's definition y(x) = a cosh((x - x0)/a) - a cosh(x0/a).
struct ReferenceSpan {
  double vertex = 0.0;
  double arc_length = 0.0;
  double far_elevation = 0.0;
};

ReferenceSpan reference_span(double span, double rise, double a) {
  const auto height = [a](double x, double vertex) {
    return a * std::cosh((x - vertex) / a) - a * std::cosh(vertex / a);
  };
  // y(D) falls as the vertex moves right; widen a bracket until it holds the root.
  double step = a;
  double low = 0.5 * span - step;
  double high = 0.5 * span + step;
  while (height(span, low) < rise || height(span, high) > rise) {
    step *= 2.0;
    low = 0.5 * span - step;
    high = 0.5 * span + step;
  }
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double middle = 0.5 * (low + high);
    (height(span, middle) > rise ? low : high) = middle;
  }
  ReferenceSpan reference;
  reference.vertex = 0.5 * (low + high);
  constexpr int kPieces = 20000;
  double previous = 0.0;
  for (int piece = 1; piece <= kPieces; ++piece) {
    const double x = span * piece / kPieces;
    const double y = height(x, reference.vertex);
    reference.arc_length += std::hypot(span / kPieces, y - previous);
    previous = y;
  }
  const double epsilon = 1e-6 * a;
  reference.far_elevation = std::atan(
      (height(span + epsilon, reference.vertex) - height(span - epsilon, reference.vertex)) /
      (2.0 * epsilon));
  return reference;
}

TEST(CatenarySpan, MatchesTheNumericReferenceOnRandomSpans) {
  Rng rng = make_rng(2018);
  std::uniform_real_distribution<double> span_draw(0.05, 8.0);
  std::uniform_real_distribution<double> rise_draw(-4.0, 4.0);
  std::uniform_real_distribution<double> log_parameter(std::log(0.3), std::log(30.0));
  for (int trial = 0; trial < 300; ++trial) {
    const double span = span_draw(rng);
    const double rise = rise_draw(rng);
    // D/a up to 6, where the reference's cosh differences still hold their digits.
    const double a = std::max(std::exp(log_parameter(rng)), span / 6.0);
    SCOPED_TRACE(testing::Message() << "D " << span << " h " << rise << " a " << a);
    const CatenarySpan fast = catenary_span(span, rise, a);
    const ReferenceSpan slow = reference_span(span, rise, a);
    EXPECT_NEAR(fast.vertex, slow.vertex, 1e-9 * (a + span));
    EXPECT_NEAR(fast.arc_length, slow.arc_length, 1e-7 * slow.arc_length);
    EXPECT_NEAR(fast.far_elevation, slow.far_elevation, 1e-6);
    EXPECT_NEAR(std::atan(fast.far_slope), fast.far_elevation, 1e-15);
    // The arc is longer than the chord; the far tangent is steeper than the chord (convexity).
    EXPECT_GE(fast.arc_length, std::hypot(span, rise));
    EXPECT_GE(fast.far_elevation, std::atan2(rise, span));
  }
}

// [Xiao2018loc: the catenary model]: with the vertex at the near end (the reel), the sensed
// (tangent) elevation fixes the chord elevation and chord / arc, whatever the tension.
TEST(CatenarySpan, ReproducesThePublishedHalfCatenaryTable) {
  const struct {
    double sensed_deg, chord_deg, chord_over_arc;
  } table[] = {{20, 10.21, 0.9949},
               {30, 15.73, 0.9884},
               {45, 25.17, 0.9739},
               {60, 37.21, 0.9547},
               {70, 47.95, 0.9430}};
  for (const double a : {0.5, 3.2, 40.0}) {
    for (const auto& row : table) {
      const double sensed = deg_to_rad(row.sensed_deg);
      const double span = a * std::asinh(std::tan(sensed));  // L_x
      const double rise = a * (std::cosh(span / a) - 1.0);   // L_y
      const CatenarySpan result = catenary_span(span, rise, a);
      EXPECT_NEAR(result.vertex, 0.0, 1e-9 * a);
      EXPECT_NEAR(rad_to_deg(result.far_elevation), row.sensed_deg, 1e-9);
      EXPECT_NEAR(rad_to_deg(std::atan2(rise, span)), row.chord_deg, 0.006);
      EXPECT_NEAR(std::hypot(span, rise) / result.arc_length, row.chord_over_arc, 6e-5);
      EXPECT_NEAR(result.arc_length, a * std::sinh(span / a), 1e-12 * a);  // Eq 5.18
    }
  }
}

// The straight reading (the arc laid along the sensed tangent) places the far end higher than
// it is, and the error grows with the length ([Xiao2018loc: reported results]).
TEST(CatenarySpan, StraightReadingIsHighAndWorsensWithLength) {
  const double a = catenary_parameter(0.19, 0.0061);
  EXPECT_NEAR(a, 0.19 / (0.0061 * 9.80665), 1e-12);
  for (const double chord_elevation : {-0.3, 0.0, 0.4, 0.8, 1.2}) {
    double previous_error = 0.0;
    for (double length = 0.5; length <= 3.01; length += 0.5) {
      const double span = length * std::cos(chord_elevation);
      const double rise = length * std::sin(chord_elevation);
      const CatenarySpan result = catenary_span(span, rise, a);
      const double read_span = result.arc_length * std::cos(result.far_elevation);
      const double read_rise = result.arc_length * std::sin(result.far_elevation);
      EXPECT_GT(read_rise, rise) << chord_elevation << " " << length;
      const double error = std::hypot(read_span - span, read_rise - rise);
      EXPECT_GT(error, previous_error) << chord_elevation << " " << length;
      previous_error = error;
    }
  }
}

TEST(CatenarySpan, DegenerateSpansStayFinite) {
  // Vertical: straight, either way up.
  CatenarySpan up = catenary_span(0.0, 2.0, 3.0);
  EXPECT_DOUBLE_EQ(up.arc_length, 2.0);
  EXPECT_DOUBLE_EQ(up.far_elevation, kPi / 2);
  CatenarySpan down = catenary_span(0.0, -2.0, 3.0);
  EXPECT_DOUBLE_EQ(down.arc_length, 2.0);
  EXPECT_DOUBLE_EQ(down.far_elevation, -kPi / 2);
  CatenarySpan point = catenary_span(0.0, 0.0, 3.0);
  EXPECT_EQ(point.arc_length, 0.0);
  EXPECT_EQ(point.far_elevation, 0.0);
  // Nearly vertical: continuous with the vertical case.
  CatenarySpan nearly = catenary_span(1e-12, 2.0, 3.0);
  EXPECT_NEAR(nearly.arc_length, 2.0, 1e-12);
  EXPECT_NEAR(nearly.far_elevation, kPi / 2, 1e-9);
  CatenarySpan tiny = catenary_span(1e-310, -1.0, 3.0);
  EXPECT_NEAR(tiny.arc_length, 1.0, 1e-12);
  EXPECT_NEAR(tiny.far_elevation, -kPi / 2, 1e-12);
  // Level: symmetric, vertex mid-span, far end rising.
  CatenarySpan level = catenary_span(4.0, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(level.vertex, 2.0);
  EXPECT_NEAR(level.arc_length, 4.0 * std::sinh(1.0), 1e-12);
  EXPECT_NEAR(level.far_slope, std::sinh(1.0), 1e-12);
  // Huge D/a: sinh overflows; the arc is infinite, the far end vertical, nothing NaN.
  for (const double rise : {-5.0, 0.0, 5.0}) {
    for (const double span : {1000.0, 2000.0, 1e6}) {
      const CatenarySpan huge = catenary_span(span, rise, 0.5);
      EXPECT_FALSE(std::isnan(huge.arc_length));
      EXPECT_FALSE(std::isnan(huge.far_elevation));
      EXPECT_FALSE(std::isnan(huge.vertex));
      EXPECT_GT(huge.arc_length, 1e200);
      EXPECT_NEAR(huge.far_elevation, kPi / 2, 1e-12);
    }
  }
  // A weightless tether is straight.
  const double weightless = catenary_parameter(0.19, 0.0);
  EXPECT_TRUE(std::isinf(weightless));
  CatenarySpan straight = catenary_span(3.0, 4.0, weightless);
  EXPECT_DOUBLE_EQ(straight.arc_length, 5.0);
  EXPECT_DOUBLE_EQ(straight.far_elevation, std::atan2(4.0, 3.0));
  // From points: the plane through both ends.
  const CatenarySpan placed = catenary_span(Vec3(1.0, 1.0, 0.5), Vec3(4.0, 5.0, 1.5), 2.0);
  EXPECT_DOUBLE_EQ(placed.horizontal_span, 5.0);
  EXPECT_DOUBLE_EQ(placed.rise, 1.0);
}

TEST(CatenarySpan, RejectsBadArguments) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(catenary_span(-1.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(catenary_span(nan, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(catenary_span(1.0, std::numeric_limits<double>::infinity(), 1.0),
               std::invalid_argument);
  EXPECT_THROW(catenary_span(1.0, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(catenary_span(1.0, 0.0, nan), std::invalid_argument);
  EXPECT_THROW(catenary_parameter(0.0, 0.0061), std::invalid_argument);
  EXPECT_THROW(catenary_parameter(0.19, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace tava
