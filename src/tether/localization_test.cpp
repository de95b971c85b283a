#include "tava/tether/localization.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "core/test_constants.hpp"
#include "tava/core/angles.hpp"
#include "tava/core/catenary.hpp"
#include "tava/core/random.hpp"
#include "tether/localization_reference.hpp"

namespace tava {
namespace {

using test_support::kHalfPi;
using test_support::kNaN;

// [Xiao2018loc: the catenary model]: sensed elevation, chord elevation (deg) and chord / arc,
// independent of the catenary parameter.
struct PublishedRow {
  double sensed_deg;
  double chord_deg;
  double ratio;
};
constexpr PublishedRow kPublishedTable[] = {
    {20.0, 10.21, 0.9949}, {30.0, 15.73, 0.9884}, {45.0, 25.17, 0.9739},
    {60.0, 37.21, 0.9547}, {70.0, 47.95, 0.9430},
};

TEST(CatenaryLocalization, MatchesThePublishedTable) {
  for (const PublishedRow& row : kPublishedTable) {
    SCOPED_TRACE(row.sensed_deg);
    const double sensed = deg_to_rad(row.sensed_deg);
    EXPECT_NEAR(rad_to_deg(catenary_chord_elevation(sensed)), row.chord_deg, 0.005);
    EXPECT_NEAR(catenary_chord_ratio(sensed), row.ratio, 5e-5);
    // The inverse of the published chord elevation lands within the table's rounding.
    EXPECT_NEAR(rad_to_deg(catenary_sensed_elevation(deg_to_rad(row.chord_deg))), row.sensed_deg,
                0.02);
  }
}

TEST(CatenaryLocalization, ClosedFormsMatchTheNumericalHalfCatenary) {
  Rng rng = make_rng(18);
  std::uniform_real_distribution<double> elevation(-deg_to_rad(85.0), deg_to_rad(85.0));
  std::uniform_real_distribution<double> arc(0.1, 30.0);
  std::uniform_real_distribution<double> azimuth(-std::numbers::pi, std::numbers::pi);
  for (int trial = 0; trial < 40; ++trial) {
    const TetherCoordinates sensed{arc(rng), elevation(rng), azimuth(rng)};
    SCOPED_TRACE(sensed.elevation);
    const TetherCoordinates slow = reference::catenary_chord_numerical(sensed);
    const TetherCoordinates fast = chord_of_free_segment(sensed, LocalizationModel::kCatenary);
    EXPECT_NEAR(fast.elevation, slow.elevation, 1e-8);
    EXPECT_NEAR(fast.length, slow.length, 1e-8 * sensed.length);
    EXPECT_EQ(fast.azimuth, sensed.azimuth);  // not corrected
  }
}

TEST(CatenaryLocalization, InverseRoundTrips) {
  Rng rng = make_rng(5);
  std::uniform_real_distribution<double> elevation(-kHalfPi, kHalfPi);
  std::uniform_real_distribution<double> length(0.0, 50.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double angle = elevation(rng);
    EXPECT_NEAR(catenary_chord_elevation(catenary_sensed_elevation(angle)), angle, 1e-12);
    EXPECT_NEAR(catenary_sensed_elevation(catenary_chord_elevation(angle)), angle, 1e-12);
    const TetherCoordinates chord{length(rng), angle, 0.3};
    const TetherCoordinates sensed = sensed_of_free_segment(chord, LocalizationModel::kCatenary);
    EXPECT_GE(std::abs(sensed.elevation), std::abs(chord.elevation));  // the tangent is steeper
    EXPECT_GE(sensed.length, chord.length);                            // the arc is longer
    const TetherCoordinates back = chord_of_free_segment(sensed, LocalizationModel::kCatenary);
    EXPECT_NEAR(back.length, chord.length, 1e-12 * (1.0 + chord.length));
    EXPECT_NEAR(back.elevation, chord.elevation, 1e-12);
    EXPECT_EQ(back.azimuth, chord.azimuth);
  }
}

TEST(CatenaryLocalization, NearTheZenithTheInverseStillRoundTrips) {
  for (const double gap : {1e-3, 1e-6, 1e-9, 1e-12, 1e-15}) {
    SCOPED_TRACE(gap);
    const double chord = kHalfPi - gap;
    const double sensed = catenary_sensed_elevation(chord);
    EXPECT_GT(sensed, chord);
    EXPECT_LE(sensed, kHalfPi);
    EXPECT_NEAR(catenary_chord_elevation(sensed), chord, 1e-14);
  }
}

TEST(CatenaryLocalization, EdgeCases) {
  EXPECT_EQ(catenary_chord_elevation(0.0), 0.0);
  EXPECT_EQ(catenary_chord_ratio(0.0), 1.0);
  EXPECT_EQ(catenary_sensed_elevation(0.0), 0.0);
  for (const double zenith : {kHalfPi, -kHalfPi}) {
    EXPECT_EQ(catenary_chord_elevation(zenith), zenith);
    EXPECT_EQ(catenary_chord_ratio(zenith), 1.0);
    EXPECT_EQ(catenary_sensed_elevation(zenith), zenith);
  }
  // Continuous at both ends: near the horizontal theta_r ~ theta_s / 2, near the zenith the
  // chord rises to it and the ratio returns to 1.
  EXPECT_NEAR(catenary_chord_elevation(1e-6), 0.5e-6, 1e-18);
  EXPECT_NEAR(catenary_chord_elevation(1e-9), 0.5e-9, 1e-24);
  EXPECT_NEAR(catenary_chord_ratio(1e-6), 1.0, 1e-12);
  const double near_zenith = kHalfPi - 1e-9;
  EXPECT_NEAR(catenary_chord_elevation(near_zenith), kHalfPi, 1e-7);
  EXPECT_NEAR(catenary_chord_ratio(near_zenith), 1.0, 1e-7);
  EXPECT_LT(catenary_chord_elevation(near_zenith), kHalfPi);
  // Odd symmetry of the angles, even symmetry of the ratio, exactly.
  Rng rng = make_rng(3);
  std::uniform_real_distribution<double> elevation(0.0, kHalfPi);
  for (int trial = 0; trial < 200; ++trial) {
    const double angle = elevation(rng);
    EXPECT_EQ(catenary_chord_elevation(-angle), -catenary_chord_elevation(angle));
    EXPECT_EQ(catenary_sensed_elevation(-angle), -catenary_sensed_elevation(angle));
    EXPECT_EQ(catenary_chord_ratio(-angle), catenary_chord_ratio(angle));
    EXPECT_LE(catenary_chord_elevation(angle), angle);  // the chord is lower
  }
  // Not an elevation.
  for (const double bad : {kNaN, 2.0, -1.6, std::numeric_limits<double>::infinity()}) {
    EXPECT_TRUE(std::isnan(catenary_chord_elevation(bad)));
    EXPECT_TRUE(std::isnan(catenary_chord_ratio(bad)));
    EXPECT_TRUE(std::isnan(catenary_sensed_elevation(bad)));
  }
}

TEST(CatenaryLocalization, MonotonicInTheSensedElevation) {
  double previous = -kHalfPi;
  for (int step = -1000; step <= 1000; ++step) {
    const double chord = catenary_chord_elevation(kHalfPi * step / 1000.0);
    EXPECT_GE(chord, previous);
    previous = chord;
  }
}

TEST(FreeSegment, StraightModelIsTheIdentity) {
  const TetherCoordinates sensed{2.5, 0.4, -1.2};
  const TetherCoordinates chord = chord_of_free_segment(sensed, LocalizationModel::kStraight);
  EXPECT_EQ(chord.length, sensed.length);
  EXPECT_EQ(chord.elevation, sensed.elevation);
  EXPECT_EQ(chord.azimuth, sensed.azimuth);
  const TetherCoordinates back = sensed_of_free_segment(chord, LocalizationModel::kStraight);
  EXPECT_EQ(back.elevation, sensed.elevation);
}

TEST(FreeSegment, ElevationBeyondTheZenithIsTheSameDirection) {
  // Sensor noise at the zenith: 0.01 rad past it, seen from the other side.
  const TetherCoordinates over{3.0, kHalfPi + 0.01, 0.5};
  for (const LocalizationModel model :
       {LocalizationModel::kStraight, LocalizationModel::kCatenary}) {
    const TetherCoordinates chord = chord_of_free_segment(over, model);
    EXPECT_LE(chord.elevation, kHalfPi);
    EXPECT_NEAR(chord.azimuth, 0.5 - std::numbers::pi, 1e-12);
    const TetherCoordinates mirrored =
        chord_of_free_segment({3.0, kHalfPi - 0.01, 0.5 - std::numbers::pi}, model);
    EXPECT_NEAR(chord.elevation, mirrored.elevation, 1e-12);
    EXPECT_NEAR(chord.length, mirrored.length, 1e-12);
  }
  // The straight model agrees with to_cartesian, which reads any elevation.
  const Vec3 direct = to_cartesian(over);
  const Vec3 normalized = to_cartesian(chord_of_free_segment(over, LocalizationModel::kStraight));
  EXPECT_TRUE(direct.isApprox(normalized, 1e-12));
}

TEST(FreeSegment, NonFiniteGivesNaN) {
  for (const LocalizationModel model :
       {LocalizationModel::kStraight, LocalizationModel::kCatenary}) {
    EXPECT_TRUE(std::isnan(chord_of_free_segment({kNaN, 0.1, 0.2}, model).length));
    EXPECT_TRUE(std::isnan(chord_of_free_segment({1.0, kNaN, 0.2}, model).elevation));
    EXPECT_TRUE(std::isnan(sensed_of_free_segment({1.0, 0.1, kNaN}, model).azimuth));
  }
}

TEST(Localize, StraightFromTheReel) {
  const ContactStack stack(Vec3(1.0, -2.0, 0.5));
  const Vec3 uav(2.0, 1.0, 2.5);
  const TetherCoordinates tether = to_tether(uav - stack.reel());
  const Vec3 located = localize(stack, {tether.length, tether.elevation, tether.azimuth},
                                LocalizationModel::kStraight);
  EXPECT_TRUE(located.isApprox(uav, 1e-12));
}

TEST(Localize, CatenaryPlacesTheUavBelowTheSensedTangent) {
  const ContactStack stack(Vec3::Zero());
  const TetherReading reading{3.0, deg_to_rad(45.0), deg_to_rad(30.0)};
  const Vec3 straight = localize(stack, reading, LocalizationModel::kStraight);
  const Vec3 catenary = localize(stack, reading, LocalizationModel::kCatenary);
  EXPECT_LT(catenary.z(), straight.z());  // the straight model places the UAV too high
  EXPECT_NEAR(catenary.norm(), 3.0 * 0.97385433980, 1e-9);
  EXPECT_NEAR(std::asin(catenary.z() / catenary.norm()), deg_to_rad(25.171819393602), 1e-9);
  EXPECT_NEAR(std::atan2(catenary.y(), catenary.x()), deg_to_rad(30.0), 1e-12);
}

TEST(Localize, WithContactsTheFreeSegmentStartsAtTheActiveAnchor) {
  ContactStack stack(Vec3::Zero());
  stack.push(Vec3(2.0, 0.0, 1.0), 1);
  stack.push(Vec3(2.0, 3.0, 1.0), 2);
  Rng rng = make_rng(11);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  for (const LocalizationModel model :
       {LocalizationModel::kStraight, LocalizationModel::kCatenary}) {
    for (int trial = 0; trial < 100; ++trial) {
      const Vec3 uav =
          stack.active().point + Vec3(coordinate(rng), coordinate(rng), coordinate(rng));
      const TetherCoordinates free =
          sensed_of_free_segment(to_tether(uav - stack.active().point), model);
      const TetherReading reading{free.length + stack.static_length(), free.elevation,
                                  free.azimuth};
      EXPECT_TRUE(localize(stack, reading, model).isApprox(uav, 1e-9));
    }
  }
}

TEST(Localize, ShortOrNonFiniteReadingsGiveNaN) {
  ContactStack stack(Vec3::Zero());
  stack.push(Vec3(3.0, 4.0, 0.0), 1);  // static length 5
  const auto located = [&](const TetherReading& reading) {
    return localize(stack, reading, LocalizationModel::kCatenary);
  };
  // Within the tolerance below the static length: at the anchor.
  EXPECT_TRUE(located({5.0 - 0.5 * kFreeLengthTolerance, 0.3, 0.1}).isApprox(Vec3(3.0, 4.0, 0.0)));
  EXPECT_TRUE(located({5.0, 0.3, 0.1}).isApprox(Vec3(3.0, 4.0, 0.0)));
  EXPECT_TRUE(located({5.0 - 2.0 * kFreeLengthTolerance, 0.3, 0.1}).array().isNaN().all());
  EXPECT_TRUE(localize(stack, {5.0 - 1e-6, 0.3, 0.1}, LocalizationModel::kCatenary, 1e-7)
                  .array()
                  .isNaN()
                  .all());
  EXPECT_TRUE(located({kNaN, 0.3, 0.1}).array().isNaN().all());
  EXPECT_TRUE(located({6.0, kNaN, 0.1}).array().isNaN().all());
  EXPECT_TRUE(located({6.0, 0.3, std::numeric_limits<double>::infinity()}).array().isNaN().all());
}

}  // namespace
}  // namespace tava

namespace tava {
namespace {

// The simulator's physics for a UAV at `chord` from its anchor: the arc and the tangent at the
// UAV of the catenary of parameter a through both ends (core/catenary, itself tested against a
// numerical reference).
TetherCoordinates hanging_reading(const Vec3& chord, double catenary_parameter) {
  const CatenarySpan span = catenary_span(Vec3::Zero(), chord, catenary_parameter);
  const double azimuth = std::atan2(chord.y(), chord.x());
  return {span.arc_length, span.far_elevation, azimuth};
}

TEST(TwoEndedCatenary, InvertsTheHangingTetherExactly) {
  Rng rng = make_rng(17);
  std::uniform_real_distribution<double> across(0.05, 6.0);
  std::uniform_real_distribution<double> up(-2.0, 5.0);
  std::uniform_real_distribution<double> direction(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> log_parameter(std::log(0.5), std::log(200.0));
  for (int trial = 0; trial < 2000; ++trial) {
    const double horizontal = across(rng);
    const double azimuth = direction(rng);
    const Vec3 chord(horizontal * std::cos(azimuth), horizontal * std::sin(azimuth), up(rng));
    const double a = std::exp(log_parameter(rng));
    const TetherCoordinates sensed = hanging_reading(chord, a);
    const Vec3 found =
        to_cartesian(chord_of_free_segment(sensed, LocalizationModel::kTwoEndedCatenary, a));
    ASSERT_LT((found - chord).norm(), 1e-9 * (1.0 + chord.norm())) << trial << " a=" << a;
    // And back: the reading the chord produces.
    const TetherCoordinates again =
        sensed_of_free_segment(to_tether(chord), LocalizationModel::kTwoEndedCatenary, a);
    ASSERT_NEAR(again.length, sensed.length, 1e-9 * sensed.length) << trial;
    ASSERT_NEAR(again.elevation, sensed.elevation, 1e-9) << trial;
    ASSERT_NEAR(wrap_angle(again.azimuth - sensed.azimuth), 0.0, 1e-12) << trial;
  }
}

TEST(TwoEndedCatenary, MatchesTheNumericalCatenaryOnRandomReadings) {
  Rng rng = make_rng(23);
  std::uniform_real_distribution<double> length(0.1, 6.0);
  std::uniform_real_distribution<double> elevation(-1.4, 1.5);
  std::uniform_real_distribution<double> log_parameter(std::log(0.5), std::log(100.0));
  for (int trial = 0; trial < 60; ++trial) {
    const TetherCoordinates sensed{length(rng), elevation(rng), 0.4};
    const double a = std::exp(log_parameter(rng));
    const Vec3 fast =
        to_cartesian(chord_of_free_segment(sensed, LocalizationModel::kTwoEndedCatenary, a));
    const Vec3 slow = to_cartesian(reference::two_ended_chord_numerical(sensed, a));
    ASSERT_LT((fast - slow).norm(), 1e-8 * (1.0 + sensed.length)) << trial << " a=" << a;
  }
}

TEST(TwoEndedCatenary, WhereTheHalfCatenaryOverCorrects) {
  // A UAV 2 m up and 1 m across its anchor hangs on the rising branch of a taut tether
  // (a = 3.2 m, the simulator's default): the half-catenary, which puts the vertex at the
  // anchor, places it far below; the two-ended model where it is.
  const double a = 0.19 / (0.0061 * kStandardGravity);
  const Vec3 chord(1.0, 0.0, 2.0);
  const TetherCoordinates sensed = hanging_reading(chord, a);
  const Vec3 two_ended =
      to_cartesian(chord_of_free_segment(sensed, LocalizationModel::kTwoEndedCatenary, a));
  const Vec3 half = to_cartesian(chord_of_free_segment(sensed, LocalizationModel::kCatenary));
  const Vec3 straight = to_cartesian(chord_of_free_segment(sensed, LocalizationModel::kStraight));
  EXPECT_LT((two_ended - chord).norm(), 1e-9);
  EXPECT_LT(half.z(), chord.z() - 0.3);
  EXPECT_GT(straight.z(), chord.z());  // the straight model is high, as published
}

TEST(TwoEndedCatenary, LimitsAndBadParameters) {
  const TetherCoordinates sensed{2.0, 0.6, 0.3};
  // Weightless (a = inf) or very taut: straight.
  const TetherCoordinates weightless =
      chord_of_free_segment(sensed, LocalizationModel::kTwoEndedCatenary, kStraightCatenary);
  EXPECT_DOUBLE_EQ(weightless.length, sensed.length);
  EXPECT_DOUBLE_EQ(weightless.elevation, sensed.elevation);
  const TetherCoordinates taut =
      chord_of_free_segment(sensed, LocalizationModel::kTwoEndedCatenary, 1e9);
  EXPECT_NEAR(taut.elevation, sensed.elevation, 1e-8);
  EXPECT_NEAR(taut.length, sensed.length, 1e-8);
  // Vertical and zero-length segments are straight; sagging ones come out below the tangent.
  EXPECT_DOUBLE_EQ(
      chord_of_free_segment({1.5, kHalfPi, 0.0}, LocalizationModel::kTwoEndedCatenary, 3.0)
          .elevation,
      kHalfPi);
  EXPECT_DOUBLE_EQ(
      chord_of_free_segment({0.0, 0.4, 0.0}, LocalizationModel::kTwoEndedCatenary, 3.0).length,
      0.0);
  EXPECT_LT(chord_of_free_segment(sensed, LocalizationModel::kTwoEndedCatenary, 3.0).elevation,
            sensed.elevation);
  // A parameter that is not positive, or NaN, is no answer.
  for (const double bad : {0.0, -1.0, kNaN}) {
    EXPECT_TRUE(std::isnan(
        chord_of_free_segment(sensed, LocalizationModel::kTwoEndedCatenary, bad).length));
    EXPECT_TRUE(std::isnan(
        sensed_of_free_segment(sensed, LocalizationModel::kTwoEndedCatenary, bad).length));
  }
}

TEST(TwoEndedCatenary, LocalizeReadsTheParameterFromTheReading) {
  ContactStack stack(Vec3(1.0, 1.0, 0.5));
  stack.push(Vec3(2.0, 1.0, 1.0), 1);
  const double a = 2.5;
  const Vec3 uav(3.0, 2.0, 2.2);
  const TetherCoordinates sensed = hanging_reading(uav - stack.active().point, a);
  const TetherReading reading{stack.static_length() + sensed.length, sensed.elevation,
                              sensed.azimuth, a};
  EXPECT_LT((localize(stack, reading, LocalizationModel::kTwoEndedCatenary) - uav).norm(), 1e-9);
}

}  // namespace
}  // namespace tava
