#include "tava/risk/risk_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "tava/core/random.hpp"
#include "tava/risk/risk_evaluator.hpp"

namespace tava {
namespace {

// A traverse element that reads the whole prefix: 0.01 per state already flown.
class PathLengthElement final : public RiskElement {
 public:
  PathLengthElement()
      : RiskElement("states_flown", RiskCategory::kTraverse,
                    ProportionalMapping{.gain = 0.01, .cap = 1.0}) {}
  std::size_t history() const override { return kWholePrefix; }
  double quantity(std::span<const RiskState> prefix) const override {
    return static_cast<double>(prefix.size() - 1);
  }
};

std::vector<RiskState> random_path(Rng& rng, int length) {
  std::uniform_int_distribution<int> step(-1, 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<RiskState> path(1);
  for (int i = 1; i < length; ++i) {
    RiskState state;
    state.position = path.back().position + 0.4 * Vec3(step(rng), step(rng), step(rng));
    state.clearance = 1.5 * unit(rng);
    state.visibility = 4.0 * unit(rng);
    state.tether_length = 8.0 * unit(rng);
    state.contact_count = step(rng) + 1;
    state.anchor_elevation = 1.57 * unit(rng);
    path.push_back(state);
  }
  return path;
}

TEST(RiskModel, DefaultHasTheSevenElementsInOrder) {
  const RiskModel model;
  EXPECT_EQ(model.element_names(),
            (std::vector<std::string>{"obstacle_distance", "visibility", "action_length", "turn",
                                      "tether_length", "contact_count", "motion_singularity"}));
  EXPECT_EQ(model.elements_in(RiskCategory::kLocale), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(model.elements_in(RiskCategory::kAction), (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(model.elements_in(RiskCategory::kTraverse), (std::vector<std::size_t>{4, 5, 6}));
  EXPECT_EQ(model.history(RiskCategory::kLocale), 1U);
  EXPECT_EQ(model.history(RiskCategory::kAction), 3U);
  EXPECT_EQ(model.history(RiskCategory::kTraverse), 1U);
  EXPECT_EQ(model.element(3).name(), "turn");
  EXPECT_THROW(model.element(7), std::out_of_range);
}

TEST(RiskModel, DisabledElementsAreLeftOut) {
  RiskConfig config;
  config.motion_singularity.enabled =
      false;  // the paper's six ([Xiao2020tava: the staircase demonstration])
  config.visibility.enabled = false;
  const RiskModel model(config);
  EXPECT_EQ(model.element_names(),
            (std::vector<std::string>{"obstacle_distance", "action_length", "turn", "tether_length",
                                      "contact_count"}));
  EXPECT_EQ(model.elements_in(RiskCategory::kLocale), (std::vector<std::size_t>{0}));
  EXPECT_EQ(model.elements_in(RiskCategory::kTraverse), (std::vector<std::size_t>{3, 4}));
  RiskConfig none;
  for (std::size_t i = 0; i < kRiskElementKindCount; ++i) {
    none.element(static_cast<RiskElementKind>(i)).enabled = false;
  }
  const RiskModel empty(none);
  EXPECT_EQ(empty.element_count(), 0U);
  EXPECT_EQ(empty.history(RiskCategory::kAction), 0U);
  EXPECT_EQ(evaluate_path_risk(empty, std::vector<RiskState>(3)).risk, 0.0);
}

TEST(RiskModel, ConfigEntriesAreTheNamedFields) {
  RiskConfig config;
  EXPECT_EQ(&config.element(RiskElementKind::kObstacleDistance), &config.obstacle_distance);
  EXPECT_EQ(&config.element(RiskElementKind::kTurn), &config.turn);
  EXPECT_EQ(&config.element(RiskElementKind::kMotionSingularity), &config.motion_singularity);
  const RiskConfig& constant = config;
  EXPECT_EQ(&constant.element(RiskElementKind::kContactCount), &config.contact_count);
}

TEST(RiskModel, CategorySumsAddUpToTheStateRisk) {
  // What a planner caches (locale and action sums) plus what it recomputes (traverse) is the
  // evaluator's state risk.
  Rng rng = make_rng(3);
  const RiskModel model;
  const std::vector<RiskState> path = random_path(rng, 40);
  const PathRisk risk = evaluate_path_risk(model, path);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::span<const RiskState> prefix(path.data(), i + 1);
    const double sum = model.log_survival(prefix, RiskCategory::kLocale) +
                       model.log_survival(prefix, RiskCategory::kAction) +
                       model.log_survival(prefix, RiskCategory::kTraverse);
    EXPECT_NEAR(sum, risk.states[i].log_survival, 1e-15);
    EXPECT_NEAR(-std::expm1(sum), risk.states[i].state_risk, 1e-15);
  }
}

TEST(RiskModel, CustomElementsAndWholePrefixHistory) {
  std::vector<std::unique_ptr<RiskElement>> elements;
  elements.push_back(std::make_unique<PathLengthElement>());
  elements.push_back(
      make_risk_element(RiskElementKind::kContactCount, ProportionalMapping::through(0.03, 1.0)));
  const RiskModel model(std::move(elements));
  EXPECT_EQ(model.element_names(), (std::vector<std::string>{"states_flown", "contact_count"}));
  EXPECT_EQ(model.history(RiskCategory::kTraverse), kWholePrefix);
  std::vector<RiskState> path(4);
  path[3].contact_count = 1;
  const PathRisk risk = evaluate_path_risk(model, path);
  EXPECT_EQ(risk.states[0].element_risk, (std::vector<double>{0.0, 0.0}));
  EXPECT_NEAR(risk.states[2].element_risk[0], 0.02, 1e-15);
  EXPECT_NEAR(risk.states[3].element_risk[0], 0.03, 1e-15);
  EXPECT_NEAR(risk.states[3].element_risk[1], 0.03, 1e-15);
  EXPECT_NEAR(risk.risk, 1.0 - 0.99 * 0.98 * 0.97 * 0.97, 1e-15);

  std::vector<std::unique_ptr<RiskElement>> with_null;
  with_null.push_back(nullptr);
  EXPECT_THROW(RiskModel{std::move(with_null)}, std::invalid_argument);
}

TEST(EvaluatePathRisk, SyntheticStaircaseLikePath) {
  // Five states on the 0.4 m grid: take-off, two steps along x, a 90° turn up, a diagonal, with
  // the paper profile's magnitudes.
  RiskConfig config = risk_profile(RiskProfile::kPaper);
  config.motion_singularity.enabled = false;
  const RiskModel model(config);
  std::vector<RiskState> path(5);
  const std::vector<Vec3> voxels = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 0, 1}, {3, 1, 1}};
  for (std::size_t i = 0; i < path.size(); ++i) {
    path[i].position = 0.4 * voxels[i];
    path[i].clearance = 1.2;   // distance risk 0.01 (the floor)
    path[i].visibility = 3.0;  // visibility risk 0
    path[i].tether_length = 1.25 + 0.4 * static_cast<double>(i);
    path[i].contact_count = i == 4 ? 1 : 0;
  }
  const PathRisk risk = evaluate_path_risk(model, path);
  ASSERT_EQ(risk.states.size(), 5U);
  const std::vector<std::vector<double>> expected = {
      {0.01, 0.0, 0.0, 0.0, 0.01, 0.0},
      {0.01, 0.0, 0.04, 0.0, 0.0132, 0.0},
      {0.01, 0.0, 0.04, 0.0, 0.0164, 0.0},
      {0.01, 0.0, 0.04, 0.04, 0.0196, 0.0},  // 90° turn up
      // (1, 1, 0) after (0, 0, 1): a 90° turn, and a face diagonal (√2 × 0.04).
      {0.01, 0.0, 0.04 * std::sqrt(2.0), 0.04, 0.0228, 0.03}};
  double survival = 1.0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(risk.states[i].element_risk.size(), expected[i].size());
    double state_survival = 1.0;
    for (std::size_t k = 0; k < expected[i].size(); ++k) {
      EXPECT_NEAR(risk.states[i].element_risk[k], expected[i][k], 1e-12)
          << "state " << i << ", " << model.element(k).name();
      state_survival *= 1.0 - expected[i][k];
    }
    EXPECT_NEAR(risk.states[i].state_risk, 1.0 - state_survival, 1e-12);
    survival *= state_survival;
  }
  EXPECT_NEAR(risk.risk, 1.0 - survival, 1e-12);
  EXPECT_NEAR(risk.log_survival, std::log(survival), 1e-12);
  EXPECT_EQ(evaluate_path_risk(model, std::vector<RiskState>{}).risk, 0.0);
}

// A straight flight along +x from straight above the reel (1 m up), `metres` long in steps of
// `step`, in open space (clearance 1 m, visibility 3 m), the tether straight from the reel.
std::vector<RiskState> open_flight(const RiskModel& model, double metres, double step) {
  std::vector<RiskState> path;
  const auto count = static_cast<int>(std::lround(metres / step));
  for (int i = 0; i <= count; ++i) {
    RiskState state;
    state.position = Vec3(step * i, 0.0, 1.0);
    state.clearance = 1.0;
    state.visibility = 3.0;
    state.tether_length = state.position.norm();
    state.anchor_elevation = std::atan2(1.0, state.position.x());
    state.exposure = model.exposure_for_step(step);
    path.push_back(state);
  }
  return path;
}

TEST(RiskProfiles, NamesAndTheDefault) {
  for (std::size_t i = 0; i < kRiskProfileCount; ++i) {
    const auto profile = static_cast<RiskProfile>(i);
    EXPECT_EQ(risk_profile_from_name(risk_profile_name(profile)), profile);
  }
  EXPECT_EQ(risk_profile_name(RiskProfile::kField), "field");
  EXPECT_EQ(risk_profile_name(RiskProfile::kPaper), "paper");
  EXPECT_FALSE(risk_profile_from_name("Paper").has_value());
  EXPECT_FALSE(risk_profile_from_name("default").has_value());
  // RiskConfig{} and a default RiskModel are the field profile.
  const RiskConfig field = risk_profile(RiskProfile::kField);
  const RiskConfig compiled;
  for (std::size_t i = 0; i < kRiskElementKindCount; ++i) {
    const auto kind = static_cast<RiskElementKind>(i);
    EXPECT_EQ(field.element(kind).mapping, compiled.element(kind).mapping);
    EXPECT_TRUE(field.element(kind).enabled);
  }
  EXPECT_EQ(RiskModel().max_risk(), field.max_risk);
  EXPECT_EQ(RiskModel().calibration_step(), field.calibration_step);
  const RiskConfig paper = risk_profile(RiskProfile::kPaper);
  EXPECT_EQ(paper.calibration_step,
            0.4);  // the staircase's voxels ([Xiao2020tava: the staircase demonstration])
  EXPECT_EQ(paper.max_risk, 0.999);
  EXPECT_EQ(RiskModel(paper).max_risk(), 0.999);
  EXPECT_NE(paper.action_length.mapping, field.action_length.mapping);
  // The cap must be a probability above 0.
  for (const double bad : {0.0, -0.1, 1.5, std::nan("")}) {
    RiskConfig config;
    config.max_risk = bad;
    EXPECT_THROW(RiskModel{config}, std::invalid_argument) << bad;
  }
}

TEST(RiskProfiles, FieldOpenFlightIsSmallAndTheHazardsCostMore) {
  const RiskModel field;
  // 10 m of open flight: clearance 1 m or more, visibility 3 m or more, no contact.
  const double open = evaluate_path_risk(field, open_flight(field, 10.0, 0.1)).risk;
  EXPECT_LE(open, 0.05);
  EXPECT_GT(open, 0.0);
  // Per metre, not per state: the same flight on a 0.4 m grid reads about the same (not
  // exactly: the start state, in the singularity cone above the reel, stands for one step of
  // either grid).
  EXPECT_NEAR(evaluate_path_risk(field, open_flight(field, 10.0, 0.4)).risk, open, 0.15 * open);
  // One metre level with the anchor (no singularity), 2 m of tether, in open space; then the
  // same metre with one hazard each: each costs clearly more.
  const auto metre = [&field](double clearance, double visibility, double tether, int contacts) {
    std::vector<RiskState> path = open_flight(field, 1.0, 0.1);
    for (RiskState& state : path) {
      state.clearance = clearance;
      state.visibility = visibility;
      state.tether_length = tether;
      state.contact_count = contacts;
      state.anchor_elevation = 0.0;
    }
    return evaluate_path_risk(field, path).risk;
  };
  const double open_metre = metre(1.0, 3.0, 2.0, 0);
  EXPECT_NEAR(open_metre, 0.0014, 1e-4);  // 0.001 flying, about 0.0004 for 2 m of tether
  EXPECT_GT(metre(0.1, 3.0, 2.0, 0), 10.0 * open_metre);  // 0.1 m from an obstacle
  EXPECT_GT(metre(1.0, 0.5, 2.0, 0), 5.0 * open_metre);   // half a metre of visibility
  EXPECT_GT(metre(1.0, 3.0, 2.0, 1), 5.0 * open_metre);   // one contact
  EXPECT_GT(metre(1.0, 3.0, 30.0, 0), 4.0 * open_metre);  // 30 m of tether
  // The paper profile reads the same open flight as most likely to fail.
  const RiskModel paper(risk_profile(RiskProfile::kPaper));
  EXPECT_GT(evaluate_path_risk(paper, open_flight(paper, 10.0, 0.4)).risk, 0.85);
}

TEST(EvaluatePathRisk, RiskNeverFallsAsThePathGrows) {
  Rng rng = make_rng(17);
  const RiskModel model;
  const std::vector<RiskState> path = random_path(rng, 50);
  double last = 0.0;
  for (std::size_t n = 0; n <= path.size(); ++n) {
    const double risk = evaluate_path_risk(model, std::span(path.data(), n)).risk;
    EXPECT_GE(risk, last);
    EXPECT_LE(risk, 1.0);
    last = risk;
  }
}

}  // namespace
}  // namespace tava
