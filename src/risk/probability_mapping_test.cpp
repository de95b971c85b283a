#include "tava/risk/probability_mapping.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/test_constants.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using test_support::kNaN;

// Runs `make`, which must throw std::invalid_argument whose message contains `fragment`.
template <typename Make>
::testing::AssertionResult refuses(Make make, const std::string& fragment) {
  try {
    make();
  } catch (const std::invalid_argument& error) {
    if (std::string(error.what()).find(fragment) == std::string::npos) {
      return ::testing::AssertionFailure() << "expected '" << fragment << "' in: " << error.what();
    }
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no std::invalid_argument was thrown";
}

TEST(ProbabilityMapping, DefaultIsAlwaysZero) {
  const ProbabilityMapping zero;
  EXPECT_EQ(zero(0.0), 0.0);
  EXPECT_EQ(zero(1e300), 0.0);
  EXPECT_EQ(zero(kInf), 0.0);  // 0 · inf would be NaN
  EXPECT_EQ(zero.kind(), "proportional");
}

TEST(ProportionalMapping, IsLinearUpToItsCap) {
  const ProbabilityMapping mapping(ProportionalMapping{0.1, 0.25});
  EXPECT_EQ(mapping(0.0), 0.0);
  EXPECT_DOUBLE_EQ(mapping(0.4), 0.04);
  EXPECT_DOUBLE_EQ(mapping(0.8), 2.0 * mapping(0.4));
  EXPECT_DOUBLE_EQ(mapping(2.0), 0.2);
  EXPECT_EQ(mapping(2.5), 0.25);  // reaches the cap
  EXPECT_EQ(mapping(100.0), 0.25);
  EXPECT_EQ(mapping(kInf), 0.25);
  EXPECT_EQ(mapping(-1.0), 0.0);  // a negative quantity gives no risk, not a negative one
  EXPECT_EQ(mapping.kind(), "proportional");
}

TEST(ProportionalMapping, ThroughAPublishedMagnitude) {
  const ProportionalMapping step = ProportionalMapping::through(0.04, 0.4);
  EXPECT_DOUBLE_EQ(step.gain, 0.1);
  EXPECT_EQ(step.cap, 1.0);
  EXPECT_NEAR(ProbabilityMapping(step)(0.4), 0.04, 1e-15);
  EXPECT_TRUE(refuses([] { ProportionalMapping::through(1.5, 1.0); }, "probability"));
  EXPECT_TRUE(refuses([] { ProportionalMapping::through(0.1, 0.0); }, "per"));
  EXPECT_TRUE(refuses([] { ProportionalMapping::through(0.1, kInf); }, "per"));
}

TEST(ProportionalMapping, Validation) {
  EXPECT_TRUE(refuses([] { ProbabilityMapping(ProportionalMapping{-0.1, 1.0}); }, "gain"));
  EXPECT_TRUE(refuses([] { ProbabilityMapping(ProportionalMapping{kInf, 1.0}); }, "gain"));
  EXPECT_TRUE(refuses([] { ProbabilityMapping(ProportionalMapping{kNaN, 1.0}); }, "gain"));
  EXPECT_TRUE(refuses([] { ProbabilityMapping(ProportionalMapping{0.1, 1.5}); }, "cap"));
  EXPECT_TRUE(refuses([] { ProbabilityMapping(ProportionalMapping{0.1, -0.1}); }, "cap"));
  EXPECT_TRUE(refuses([] { ProbabilityMapping(ProportionalMapping{0.1, kNaN}); }, "cap"));
  EXPECT_TRUE(refuses([] { ProbabilityMapping(ProportionalMapping{0.1, 1.0})(kNaN); }, "NaN"));
}

TEST(TrapezoidMapping, HasFourLinearPieces) {
  const ProbabilityMapping mapping(
      TrapezoidMapping{.a = 1.0, .b = 2.0, .c = 4.0, .d = 8.0, .peak = 0.5, .base = 0.1});
  EXPECT_EQ(mapping(-kInf), 0.1);
  EXPECT_EQ(mapping(0.0), 0.1);
  EXPECT_EQ(mapping(1.0), 0.1);
  EXPECT_DOUBLE_EQ(mapping(1.5), 0.3);  // half way up
  EXPECT_DOUBLE_EQ(mapping(2.0), 0.5);
  EXPECT_DOUBLE_EQ(mapping(3.0), 0.5);
  EXPECT_DOUBLE_EQ(mapping(4.0), 0.5);
  EXPECT_DOUBLE_EQ(mapping(6.0), 0.3);  // half way down
  EXPECT_DOUBLE_EQ(mapping(8.0), 0.1);
  EXPECT_EQ(mapping(kInf), 0.1);
  EXPECT_EQ(mapping.kind(), "trapezoid");
}

TEST(TrapezoidMapping, ShouldersKeepFullMembership) {
  // Distance-like: highest risk at and below 0, none far away.
  const ProbabilityMapping near(TrapezoidMapping{.c = 0.0, .d = 1.0, .peak = 0.04, .base = 0.0});
  EXPECT_EQ(near(-5.0), 0.04);
  EXPECT_EQ(near(0.0), 0.04);
  EXPECT_DOUBLE_EQ(near(0.25), 0.03);
  EXPECT_EQ(near(1.0), 0.0);
  EXPECT_EQ(near(kInf), 0.0);  // no obstacle in range
  EXPECT_EQ(near(-kInf), 0.04);
  // Singularity-like: none below a, full above b.
  const ProbabilityMapping high(TrapezoidMapping{.a = 1.0, .b = 1.5, .peak = 0.1});
  EXPECT_EQ(high(0.0), 0.0);
  EXPECT_DOUBLE_EQ(high(1.25), 0.05);
  EXPECT_EQ(high(1.5), 0.1);
  EXPECT_EQ(high(kInf), 0.1);
  // Both shoulders: a constant.
  const ProbabilityMapping constant(TrapezoidMapping{.peak = 0.2});
  EXPECT_EQ(constant(-kInf), 0.2);
  EXPECT_EQ(constant(3.0), 0.2);
  // A crisp interval: vertical edges.
  const ProbabilityMapping crisp(TrapezoidMapping{.a = 1, .b = 1, .c = 2, .d = 2, .peak = 1});
  EXPECT_EQ(crisp(0.999), 0.0);
  EXPECT_EQ(crisp(1.0), 1.0);
  EXPECT_EQ(crisp(2.0), 1.0);
  EXPECT_EQ(crisp(2.001), 0.0);
}

TEST(TrapezoidMapping, AnInvertedShapeIsAllowed) {
  // base above peak: lowest risk where membership is full.
  const ProbabilityMapping dip(
      TrapezoidMapping{.a = 0, .b = 1, .c = 2, .d = 3, .peak = 0.0, .base = 0.3});
  EXPECT_EQ(dip(-1.0), 0.3);
  EXPECT_EQ(dip(1.5), 0.0);
  EXPECT_DOUBLE_EQ(dip(2.5), 0.15);
}

TEST(TrapezoidMapping, Validation) {
  const auto make = [](TrapezoidMapping shape) { ProbabilityMapping{shape}; };
  EXPECT_TRUE(refuses([&] { make({.a = 0, .b = 1, .c = 2, .d = 3, .peak = 1.5}); }, "peak"));
  EXPECT_TRUE(refuses([&] { make({.a = 0, .b = 1, .c = 2, .d = 3, .peak = -0.5}); }, "peak"));
  EXPECT_TRUE(
      refuses([&] { make({.a = 0, .b = 1, .c = 2, .d = 3, .peak = 0.5, .base = 2}); }, "base"));
  EXPECT_TRUE(refuses([&] { make({.a = 0, .b = 1, .c = 2, .d = 3, .peak = kNaN}); }, "peak"));
  EXPECT_TRUE(refuses([&] { make({.a = 2, .b = 1, .c = 2, .d = 3, .peak = 0.5}); }, "b must"));
  EXPECT_TRUE(refuses([&] { make({.a = 0, .b = 3, .c = 2, .d = 3, .peak = 0.5}); }, "c must"));
  EXPECT_TRUE(refuses([&] { make({.a = 0, .b = 1, .c = 4, .d = 3, .peak = 0.5}); }, "d must"));
  EXPECT_TRUE(refuses([&] { make({.a = kNaN, .b = 1, .c = 2, .d = 3, .peak = 0.5}); }, "a"));
  EXPECT_TRUE(refuses([&] { make({.a = 0, .b = 1, .c = kNaN, .d = 3, .peak = 0.5}); }, "c"));
  // Half a shoulder: a rise from −inf to a finite b, or an infinite inner corner.
  EXPECT_TRUE(refuses([&] { make({.a = -kInf, .b = 1, .c = 2, .d = 3, .peak = 0.5}); }, "a, b"));
  EXPECT_TRUE(refuses([&] { make({.a = 0, .b = 1, .c = 2, .d = kInf, .peak = 0.5}); }, "c, d"));
  EXPECT_TRUE(refuses([&] { make({.a = 0, .b = kInf, .peak = 0.5}); }, "a, b"));
  EXPECT_TRUE(refuses([&] { make({.c = -kInf, .d = 1.0, .peak = 0.5}); }, "c, d"));
}

TEST(TableMapping, InterpolatesAndClamps) {
  const ProbabilityMapping mapping(TableMapping{{0.0, 1.0, 3.0}, {0.0, 0.2, 0.1}});
  EXPECT_EQ(mapping(-kInf), 0.0);
  EXPECT_EQ(mapping(-1.0), 0.0);
  EXPECT_EQ(mapping(0.0), 0.0);
  EXPECT_DOUBLE_EQ(mapping(0.5), 0.1);
  EXPECT_DOUBLE_EQ(mapping(1.0), 0.2);
  EXPECT_DOUBLE_EQ(mapping(2.0), 0.15);
  EXPECT_DOUBLE_EQ(mapping(3.0), 0.1);
  EXPECT_EQ(mapping(10.0), 0.1);
  EXPECT_EQ(mapping(kInf), 0.1);
  EXPECT_EQ(mapping.kind(), "table");
  const ProbabilityMapping single(TableMapping{{2.0}, {0.3}});
  EXPECT_EQ(single(-1.0), 0.3);
  EXPECT_EQ(single(5.0), 0.3);
}

TEST(TableMapping, AgreesWithLinearInterpolationOnRandomTables) {
  Rng rng = make_rng(20240505);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    TableMapping table;
    double x = -2.0 + unit(rng);
    const int points = 1 + trial % 7;
    for (int i = 0; i < points; ++i) {
      table.x.push_back(x);
      table.probability.push_back(unit(rng));
      x += 0.01 + unit(rng);
    }
    const ProbabilityMapping mapping(table);
    for (int query = 0; query < 20; ++query) {
      const double q = -3.0 + 10.0 * unit(rng);
      // Reference: a linear scan for the segment.
      double expected = q <= table.x.front() ? table.probability.front() : table.probability.back();
      for (std::size_t i = 1; i < table.x.size(); ++i) {
        if (q > table.x[i - 1] && q <= table.x[i]) {
          const double t = (q - table.x[i - 1]) / (table.x[i] - table.x[i - 1]);
          expected = (1 - t) * table.probability[i - 1] + t * table.probability[i];
        }
      }
      EXPECT_NEAR(mapping(q), expected, 1e-12);
      EXPECT_GE(mapping(q), 0.0);
      EXPECT_LE(mapping(q), 1.0);
    }
  }
}

TEST(TableMapping, Validation) {
  const auto make = [](TableMapping shape) { ProbabilityMapping{std::move(shape)}; };
  EXPECT_TRUE(refuses([&] { make({{}, {}}); }, "at least one point"));
  EXPECT_TRUE(refuses([&] { make({{0.0, 1.0}, {0.1}}); }, "one value per x"));
  EXPECT_TRUE(refuses([&] { make({{0.0, 2.0, 1.0}, {0.1, 0.2, 0.3}}); }, "x[2]"));
  EXPECT_TRUE(refuses([&] { make({{0.0, 2.0, 1.0}, {0.1, 0.2, 0.3}}); }, "sorted"));
  EXPECT_TRUE(refuses([&] { make({{0.0, 0.0}, {0.1, 0.2}}); }, "x[1]"));  // not strictly
  EXPECT_TRUE(refuses([&] { make({{0.0, kNaN}, {0.1, 0.2}}); }, "x[1]"));
  EXPECT_TRUE(refuses([&] { make({{0.0, kInf}, {0.1, 0.2}}); }, "finite"));
  EXPECT_TRUE(refuses([&] { make({{0.0, 1.0}, {0.1, 1.5}}); }, "probability[1]"));
  EXPECT_TRUE(refuses([&] { make({{0.0, 1.0}, {kNaN, 0.5}}); }, "probability[0]"));
  EXPECT_TRUE(refuses([&] { ProbabilityMapping(TableMapping{{0.0}, {0.1}})(kNaN); }, "NaN"));
}

TEST(ProbabilityMapping, StaysInTheUnitIntervalOnRandomShapes) {
  Rng rng = make_rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    double corners[4];
    for (double& corner : corners) {
      corner = -5.0 + 10.0 * unit(rng);
    }
    std::sort(std::begin(corners), std::end(corners));
    const ProbabilityMapping trapezoid(TrapezoidMapping{.a = corners[0],
                                                        .b = corners[1],
                                                        .c = corners[2],
                                                        .d = corners[3],
                                                        .peak = unit(rng),
                                                        .base = unit(rng)});
    const ProbabilityMapping proportional(ProportionalMapping{10.0 * unit(rng), unit(rng)});
    for (int query = 0; query < 20; ++query) {
      const double q = -8.0 + 16.0 * unit(rng);
      for (const ProbabilityMapping* mapping : {&trapezoid, &proportional}) {
        const double p = (*mapping)(q);
        EXPECT_GE(p, 0.0);
        EXPECT_LE(p, 1.0);
      }
    }
  }
}

}  // namespace
}  // namespace tava
