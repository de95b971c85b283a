#include "tava/risk/risk_evaluator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "tava/core/random.hpp"

namespace tava {
namespace {

using Table = std::vector<std::vector<double>>;

// [Xiao2020tava: the staircase demonstration]: the staircase paths' per-state tables, one row per
// state, columns Dist, Vis, ActLen, Turn, TetLen, Contacts. The printed tables merge equal rows
// ("1–3", "4–5"); they are expanded here. The last value of each printed row is the state risk
// column.
struct PrintedRow {
  std::vector<double> element_risk;
  double printed_state_risk;
  int repeat;
};

std::vector<PrintedRow> red_path() {
  return {{{.01, .02, 0, 0, .01, 0}, .04, 1},     {{.01, .02, .04, 0, .01, 0}, .08, 3},
          {{.01, .01, .04, 0, .02, 0}, .08, 2},   {{.01, .01, .06, .05, .02, 0}, .14, 1},
          {{.01, .01, .05, .05, .03, 0}, .14, 1}, {{.01, .01, .05, 0, .04, 0}, .11, 1},
          {{.02, .02, .04, .05, .04, 0}, .16, 1}, {{.03, .04, .05, .05, .04, 0}, .19, 1}};
}

std::vector<PrintedRow> green_path() {
  return {{{.01, .02, 0, 0, .01, 0}, .04, 1},     {{.01, .02, .04, 0, .01, 0}, .08, 3},
          {{.03, .01, .06, .05, .02, 0}, .16, 1}, {{.04, .01, .06, 0, .02, 0}, .12, 1},
          {{.02, .01, .06, 0, .03, 0}, .12, 1},   {{.01, 0, .05, .05, .03, 0}, .13, 1}};
}

Table element_table(const std::vector<PrintedRow>& rows) {
  Table table;
  for (const PrintedRow& row : rows) {
    for (int i = 0; i < row.repeat; ++i) {
      table.push_back(row.element_risk);
    }
  }
  return table;
}

// The printed state-risk column as one-element rows.
Table state_column(const std::vector<PrintedRow>& rows) {
  Table table;
  for (const PrintedRow& row : rows) {
    for (int i = 0; i < row.repeat; ++i) {
      table.push_back({row.printed_state_risk});
    }
  }
  return table;
}

TEST(WorkedExample, Table3Point1) {
  // [Xiao2020risk: elements to probabilities], Table 3.1: 12 states of a 2-D grid path; the listed
  // values are failure probabilities (the digest notes the column header says otherwise). One
  // element per state.
  const Table failures = {{0.01}, {0},    {0},    {0.04}, {0.04}, {0.02},
                          {0.11}, {0.05}, {0.03}, {0.03}, {0.06}, {0.07}};
  const PathRisk path = evaluate_risk_table(failures);
  ASSERT_EQ(path.states.size(), 12U);
  EXPECT_NEAR(path.risk, 0.38, 0.005);  // product of the P(F_i) is 0.62
  EXPECT_NEAR(path.risk, 0.378170073923647, 1e-12);
  EXPECT_DOUBLE_EQ(path.states[6].state_risk, 0.11);
}

// What the staircase tables hold, checked here and recorded in docs/architecture.md:
// - Each printed state risk is 1 − Π_k (1 − r_k) of its row, rounded to two decimals, on all 19
//   rows. It is not the sum: the sums of red states 6, 7, 9, 10 (0.15, 0.15, 0.17, 0.21) and of
//   green states 4, 5, 7 (0.17, 0.13, 0.14) differ from the printed 0.14, 0.14, 0.16, 0.19 and
//   0.16, 0.12, 0.13.
// - From the per-element columns Eq 3.7 gives 0.7143 and 0.5752: the paper's printed 0.714 and
//   0.575 exactly.
// - From the rounded state-risk column it gives 0.7166 and 0.5769, the 0.717 and 0.577 one gets
//   recomputing [Xiao2020tava: the staircase demonstration] by hand: the difference from the
//   paper is the rounding of the printed column, not an error in the paper.
TEST(WorkedExample, StaircaseStateRiskColumnIsTheProductNotTheSum) {
  for (const auto& rows : {red_path(), green_path()}) {
    for (const PrintedRow& row : rows) {
      const double product = combine_risks(row.element_risk);
      EXPECT_NEAR(product, row.printed_state_risk, 0.005) << "state risk is 1 − Π(1 − r_k)";
      EXPECT_EQ(std::round(product * 100.0) / 100.0, row.printed_state_risk);
    }
  }
  // Rows where the sum disagrees with the printed column (red state 6, green state 4).
  const std::vector<double> red_state_6 = red_path()[3].element_risk;
  double sum = 0.0;
  for (const double r : red_state_6) {
    sum += r;
  }
  EXPECT_NEAR(sum, 0.15, 1e-12);
  EXPECT_EQ(red_path()[3].printed_state_risk, 0.14);
}

TEST(WorkedExample, StaircasePathRisksFromTheElementColumns) {
  const PathRisk red = evaluate_risk_table(element_table(red_path()));
  const PathRisk green = evaluate_risk_table(element_table(green_path()));
  ASSERT_EQ(red.states.size(), 11U);   // states 0..10
  ASSERT_EQ(green.states.size(), 8U);  // states 0..7
  // The paper prints 0.714 and 0.575; the element columns reproduce both to the last digit.
  EXPECT_NEAR(red.risk, 0.714, 0.0005);
  EXPECT_NEAR(green.risk, 0.575, 0.0005);
  EXPECT_NEAR(red.risk, 0.7142955047831787, 1e-12);
  EXPECT_NEAR(green.risk, 0.5752245813017944, 1e-12);
  // Per-state breakdown: state 10 of red, element by element.
  EXPECT_EQ(red.states[10].element_risk, (std::vector<double>{.03, .04, .05, .05, .04, 0}));
  EXPECT_NEAR(red.states[10].state_risk, 0.1932, 5e-5);
}

TEST(WorkedExample, StaircasePathRisksFromThePrintedStateColumn) {
  // 0.717 and 0.577 by hand (the paper prints 0.714 and 0.575): Eq 3.7 over the state-risk
  // column as printed, i.e. after rounding each state risk to two decimals.
  const PathRisk red = evaluate_risk_table(state_column(red_path()));
  const PathRisk green = evaluate_risk_table(state_column(green_path()));
  EXPECT_NEAR(red.risk, 0.717, 0.001);
  EXPECT_NEAR(green.risk, 0.577, 0.001);
}

TEST(WorkedExample, StaircaseUtilityChoosesGreen) {
  // [Xiao2020tava: the staircase demonstration]: red reward 1.0, green 0.9; utility = reward /
  // risk. The paper prints 1.401 and 1.565 and chose green, although red's reward is higher.
  const double red_risk = evaluate_risk_table(element_table(red_path())).risk;
  const double green_risk = evaluate_risk_table(element_table(green_path())).risk;
  const double red_utility = 1.0 / red_risk;
  const double green_utility = 0.9 / green_risk;
  EXPECT_NEAR(red_utility, 1.401, 0.002);
  EXPECT_NEAR(green_utility, 1.565, 0.001);
  EXPECT_GT(green_utility, red_utility);
  // The same from the printed state column (0.717 / 0.577).
  const double red_printed = evaluate_risk_table(state_column(red_path())).risk;
  const double green_printed = evaluate_risk_table(state_column(green_path())).risk;
  EXPECT_GT(0.9 / green_printed, 1.0 / red_printed);
  // [Xiao2020tava: the staircase demonstration] says red would look safer under an additive state
  // risk; these tables do not bear that out: red's printed state risks sum to 1.18 and green's to
  // 0.81 (red is longer). What an additive risk gets wrong here is the magnitude: a sum above 1 is
  // no probability.
  double red_sum = 0.0;
  for (const auto& row : state_column(red_path())) {
    red_sum += row[0];
  }
  double green_sum = 0.0;
  for (const auto& row : state_column(green_path())) {
    green_sum += row[0];
  }
  EXPECT_NEAR(red_sum, 1.18, 1e-12);
  EXPECT_NEAR(green_sum, 0.81, 1e-12);
}

TEST(Evaluator, LogSumMatchesTheNaiveProductOnRandomTables) {
  Rng rng = make_rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> length(0, 40);
  for (int trial = 0; trial < 300; ++trial) {
    Table table(static_cast<std::size_t>(length(rng)));
    // Scales from tiny to large risks, so both ends of log1p are exercised.
    const double scale = std::pow(10.0, -6.0 * unit(rng));
    for (auto& row : table) {
      row.resize(static_cast<std::size_t>(1 + trial % 7));
      for (double& r : row) {
        r = scale * unit(rng);
      }
    }
    double survival = 1.0;
    for (const auto& row : table) {
      double state_survival = 1.0;
      for (const double r : row) {
        state_survival *= 1.0 - r;
      }
      survival *= state_survival;
    }
    const PathRisk path = evaluate_risk_table(table);
    EXPECT_NEAR(path.risk, 1.0 - survival, 1e-12);
    EXPECT_NEAR(path.log_survival, std::log(survival), 1e-10);
    for (std::size_t i = 0; i < table.size(); ++i) {
      double state_survival = 1.0;
      for (const double r : table[i]) {
        state_survival *= 1.0 - r;
      }
      EXPECT_NEAR(path.states[i].state_risk, 1.0 - state_survival, 1e-14);
    }
  }
}

TEST(Evaluator, TinyRisksKeepTheirAccuracy) {
  // 1000 states of r = 1e-18: the naive product of (1 − r) is exactly 1 in double, risk 0.
  const Table table(1000, std::vector<double>{1e-18});
  EXPECT_NEAR(evaluate_risk_table(table).risk, 1e-15, 1e-27);
}

TEST(Evaluator, EdgeCases) {
  EXPECT_EQ(evaluate_risk_table({}).risk, 0.0);
  EXPECT_EQ(evaluate_risk_table({{}, {}}).risk, 0.0);
  EXPECT_FALSE(std::signbit(evaluate_risk_table({{0.0, 0.0}}).risk));  // +0, not −0
  const PathRisk certain = evaluate_risk_table({{0.1}, {1.0, 0.2}, {0.0}});
  EXPECT_EQ(certain.risk, 1.0);
  EXPECT_EQ(certain.states[1].state_risk, 1.0);
  EXPECT_EQ(certain.log_survival, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(combine_risks(std::vector<double>{}), 0.0);
  EXPECT_DOUBLE_EQ(combine_risks(std::vector<double>{0.5, 0.5}), 0.75);
}

TEST(Evaluator, RefusesNonProbabilities) {
  EXPECT_THROW(evaluate_risk_table({{0.1}, {0.2, 1.5}}), std::invalid_argument);
  EXPECT_THROW(evaluate_risk_table({{-0.1}}), std::invalid_argument);
  EXPECT_THROW(evaluate_risk_table({{std::nan("")}}), std::invalid_argument);
  EXPECT_THROW(combine_risks(std::vector<double>{0.2, 2.0}), std::invalid_argument);
  try {
    evaluate_risk_table({{0.1}, {0.2, 1.5}});
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("state 1, element 1"), std::string::npos);
  }
}

}  // namespace
}  // namespace tava
