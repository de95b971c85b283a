#include "tava/scenario/risk_config.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenario/scenario_test_support.hpp"
#include "tava/core/angles.hpp"
#include "tava/core/error.hpp"
#include "tava/risk/risk_element.hpp"

namespace tava {
namespace {

using testing_support::raises_input_error;

const std::string kConfigDir = std::string(TAVA_SOURCE_DIR) + "/config/";

::testing::AssertionResult risk_config_rejects(const std::string& text, int line,
                                               const std::vector<std::string>& fragments) {
  return raises_input_error([&] { parse_risk_config(text, "risk.yaml"); }, "risk.yaml", line,
                            fragments);
}

void expect_same_config(const RiskConfig& loaded, const RiskConfig& compiled) {
  for (std::size_t i = 0; i < kRiskElementKindCount; ++i) {
    const auto kind = static_cast<RiskElementKind>(i);
    EXPECT_EQ(loaded.element(kind).enabled, compiled.element(kind).enabled) << element_name(kind);
    EXPECT_EQ(loaded.element(kind).mapping, compiled.element(kind).mapping) << element_name(kind);
  }
  EXPECT_EQ(loaded.calibration_step, compiled.calibration_step);
  EXPECT_EQ(loaded.max_risk, compiled.max_risk);
}

// Each profile's file writes every key, so it is read from the default (the field profile):
// the paper file equals the paper profile without naming it.
TEST(RiskConfigFile, ShippedProfilesEqualTheCompiledOnes) {
  {
    SCOPED_TRACE("risk-field.yaml");
    expect_same_config(load_risk_config(kConfigDir + "risk-field.yaml"), RiskConfig{});
  }
  {
    SCOPED_TRACE("risk-paper.yaml");
    expect_same_config(load_risk_config(kConfigDir + "risk-paper.yaml"),
                       risk_profile(RiskProfile::kPaper));
  }
}

TEST(RiskConfigFile, AProfileThenOverrides) {
  SCOPED_TRACE("profile: paper");
  expect_same_config(parse_risk_config("profile: paper\n", "risk.yaml"),
                     risk_profile(RiskProfile::kPaper));
  expect_same_config(parse_risk_config("profile: field\n", "risk.yaml"), RiskConfig{});
  // The keys beside the profile override it, whatever their order in the file.
  const RiskConfig tuned = parse_risk_config(
      "elements:\n"
      "  contact_count: {enabled: false}\n"
      "max_risk: 0.9\n"
      "profile: paper\n",
      "risk.yaml");
  const RiskConfig paper = risk_profile(RiskProfile::kPaper);
  EXPECT_FALSE(tuned.contact_count.enabled);
  EXPECT_EQ(tuned.max_risk, 0.9);
  EXPECT_EQ(tuned.turn.mapping, paper.turn.mapping);
  EXPECT_EQ(tuned.calibration_step, paper.calibration_step);
  EXPECT_EQ(parse_risk_config("max_risk: 1\n", "risk.yaml").max_risk, 1.0);  // no cap
}

TEST(RiskConfigFile, RefusesUnknownProfilesAndBadCaps) {
  EXPECT_TRUE(
      risk_config_rejects("elements: {}\nprofile: fast\n", 2,
                          {"key 'profile'", "unknown risk profile 'fast'", "field, paper"}));
  EXPECT_TRUE(risk_config_rejects("profile: [paper]\n", 1, {"key 'profile'"}));
  EXPECT_TRUE(risk_config_rejects("max_risk: 0\n", 1, {"key 'max_risk'", "above 0"}));
  EXPECT_TRUE(risk_config_rejects("max_risk: 1.5\n", 1, {"key 'max_risk'", "probability"}));
  EXPECT_TRUE(risk_config_rejects("max_risk: high\n", 1, {"key 'max_risk'", "number"}));
}

TEST(RiskConfigFile, ReadsTheCalibrationStepAndRefusesABadOne) {
  EXPECT_EQ(parse_risk_config("calibration_step: 0.25\n", "risk.yaml").calibration_step, 0.25);
  EXPECT_TRUE(risk_config_rejects("calibration_step: 0\n", 1, {"calibration_step"}));
  EXPECT_TRUE(risk_config_rejects("elements: {}\ncalibration_step: -1\n", 2, {"calibration_step"}));
  EXPECT_TRUE(risk_config_rejects("calibration_step: fast\n", 1, {"calibration_step"}));
}

TEST(RiskConfigFile, ReadsEveryShapeAndConvertsDegrees) {
  const std::string text =
      "elements:\n"
      "  turn:\n"
      "    table: {x_deg: [0, 90, 180], probability: [0, 0.05, 0.1]}\n"
      "  contact_count: {enabled: false}\n"
      "  obstacle_distance:\n"
      "    trapezoid: {rise: [-1, 0], fall: [0.5, 2], peak: 0.3, base: 0.02}\n"
      "  motion_singularity:\n"
      "    proportional: {probability: 0.1, per_deg: 90, cap: 0.05}\n"
      "  tether_length:\n"
      "    proportional: {probability: 0.01, per: 2}\n";
  const RiskConfig config = parse_risk_config(text, "risk.yaml");
  EXPECT_EQ(config.turn.mapping,
            ProbabilityMapping(
                TableMapping{{0.0, deg_to_rad(90.0), deg_to_rad(180.0)}, {0.0, 0.05, 0.1}}));
  EXPECT_NEAR(config.turn.mapping(deg_to_rad(45.0)), 0.025, 1e-15);
  EXPECT_FALSE(config.contact_count.enabled);
  EXPECT_EQ(config.contact_count.mapping, RiskConfig{}.contact_count.mapping);  // kept
  EXPECT_EQ(config.obstacle_distance.mapping,
            ProbabilityMapping(TrapezoidMapping{
                .a = -1.0, .b = 0.0, .c = 0.5, .d = 2.0, .peak = 0.3, .base = 0.02}));
  const auto& singularity =
      std::get<ProportionalMapping>(config.motion_singularity.mapping.shape());
  EXPECT_DOUBLE_EQ(singularity.gain, 0.1 / deg_to_rad(90.0));
  EXPECT_EQ(singularity.cap, 0.05);
  EXPECT_EQ(config.tether_length.mapping,
            ProbabilityMapping(ProportionalMapping::through(0.01, 2.0)));
  EXPECT_EQ(std::get<ProportionalMapping>(config.tether_length.mapping.shape()).cap, 1.0);
  // Elements the file leaves out keep their defaults.
  EXPECT_EQ(config.visibility.mapping, RiskConfig{}.visibility.mapping);
  EXPECT_TRUE(config.visibility.enabled);
}

TEST(RiskConfigFile, ShouldersAndDefaults) {
  const RiskConfig config = parse_risk_config(
      "elements:\n"
      "  visibility: {trapezoid: {fall: [1, 2], peak: 0.5}}\n"
      "  obstacle_distance: {trapezoid: {rise: [1, 2], peak: 0.5}}\n"
      "  action_length: {trapezoid: {peak: 0.01}}\n",
      "risk.yaml");
  EXPECT_EQ(config.visibility.mapping,
            ProbabilityMapping(TrapezoidMapping{.c = 1.0, .d = 2.0, .peak = 0.5, .base = 0.0}));
  EXPECT_EQ(config.obstacle_distance.mapping,
            ProbabilityMapping(TrapezoidMapping{.a = 1.0, .b = 2.0, .peak = 0.5}));
  EXPECT_EQ(config.action_length.mapping(123.0), 0.01);  // both shoulders: a constant
  // No elements at all: every default.
  const RiskConfig bare = parse_risk_config("elements: {}\n", "risk.yaml");
  EXPECT_EQ(bare.turn.mapping, RiskConfig{}.turn.mapping);
  const RiskConfig comment_only = parse_risk_config("# nothing\nelements:\n  {}\n", "risk.yaml");
  EXPECT_TRUE(comment_only.motion_singularity.enabled);
}

TEST(RiskConfigFile, RefusesProbabilitiesOutsideTheUnitInterval) {
  EXPECT_TRUE(
      risk_config_rejects("elements:\n"
                          "  contact_count:\n"
                          "    proportional: {probability: 1.5, per: 1}\n",
                          3,
                          {"key 'elements.contact_count.proportional.probability'",
                           "must be a probability from 0 to 1, got 1.5"}));
  EXPECT_TRUE(
      risk_config_rejects("elements:\n"
                          "  turn:\n"
                          "    proportional:\n"
                          "      probability: 0.02\n"
                          "      per_deg: 45\n"
                          "      cap: 2\n",
                          6, {"elements.turn.proportional.cap", "probability"}));
  EXPECT_TRUE(
      risk_config_rejects("elements:\n  visibility: {trapezoid: {fall: [1, 2], peak: -0.1}}\n", 2,
                          {"elements.visibility.trapezoid.peak", "got -0.1"}));
  EXPECT_TRUE(
      risk_config_rejects("elements:\n  visibility: {trapezoid: {fall: [1, 2], peak: 0.1, "
                          "base: 1.01}}\n",
                          2, {"elements.visibility.trapezoid.base"}));
  EXPECT_TRUE(
      risk_config_rejects("elements:\n"
                          "  turn:\n"
                          "    table:\n"
                          "      x_deg: [0, 90]\n"
                          "      probability: [0.1,\n"
                          "                    7]\n",
                          6, {"elements.turn.table.probability[1]", "probability"}));
}

TEST(RiskConfigFile, RefusesUnknownElementsAndKeys) {
  EXPECT_TRUE(
      risk_config_rejects("elements:\n"
                          "  turn: {enabled: true}\n"
                          "  wind_gusts: {enabled: true}\n",
                          3, {"key 'elements.wind_gusts'", "unknown key", "obstacle_distance"}));
  EXPECT_TRUE(risk_config_rejects("elements:\n  contact_counts: {enabled: false}\n", 2,
                                  {"did you mean 'contact_count'"}));
  EXPECT_TRUE(risk_config_rejects(
      "risk: {}\n", 1,
      {"key 'risk'", "allowed keys here: profile, calibration_step, max_risk, elements"}));
  // Angles need their unit in the key.
  EXPECT_TRUE(
      risk_config_rejects("elements:\n  turn: {proportional: {probability: 0.02, per: 45}}\n", 2,
                          {"elements.turn.proportional.per", "did you mean 'per_deg'"}));
  EXPECT_TRUE(risk_config_rejects(
      "elements:\n  action_length: {proportional: {probability: 0.02, per_deg: 45}}\n", 2,
      {"elements.action_length.proportional.per_deg", "unknown key"}));
  EXPECT_TRUE(risk_config_rejects("elements:\n  turn: {curve: {x: 1}}\n", 2,
                                  {"elements.turn.curve", "proportional, trapezoid, table"}));
  EXPECT_TRUE(
      risk_config_rejects("elements:\n"
                          "  turn:\n"
                          "    enabled: true\n"
                          "    enabled: false\n",
                          4, {"written twice"}));
}

TEST(RiskConfigFile, RefusesWrongTypes) {
  EXPECT_TRUE(risk_config_rejects("elements:\n  turn: {enabled: 1}\n", 2,
                                  {"elements.turn.enabled", "must be true or false"}));
  EXPECT_TRUE(risk_config_rejects(
      "elements:\n  turn:\n    proportional: {probability: high, per_deg: 45}\n", 3,
      {"elements.turn.proportional.probability", "must be a number"}));
  EXPECT_TRUE(risk_config_rejects(
      "elements:\n  turn: {proportional: {probability: \"0.1\", per_deg: 45}}\n", 2,
      {"must be a number"}));
  EXPECT_TRUE(risk_config_rejects("elements:\n  turn: off\n", 2, {"elements.turn", "mapping"}));
  EXPECT_TRUE(risk_config_rejects("elements: [turn]\n", 1, {"key 'elements'", "mapping"}));
  EXPECT_TRUE(risk_config_rejects("elements:\n  visibility: {trapezoid: {fall: 1.0, peak: 0.1}}\n",
                                  2, {"elements.visibility.trapezoid.fall", "must be a list"}));
  EXPECT_TRUE(risk_config_rejects(
      "elements:\n  visibility: {trapezoid: {fall: [1, 2, 3], peak: 0.1}}\n", 2, {"two numbers"}));
  EXPECT_TRUE(
      risk_config_rejects("elements:\n  visibility: {trapezoid: {fall: [1, .nan], peak: 0.1}}\n", 2,
                          {"elements.visibility.trapezoid.fall[1]", "finite"}));
  EXPECT_TRUE(risk_config_rejects("just text\n", 1, {"mapping"}));
}

TEST(RiskConfigFile, RefusesInconsistentShapes) {
  EXPECT_TRUE(
      risk_config_rejects("elements:\n"
                          "  turn:\n"
                          "    proportional: {probability: 0.02, per_deg: 45}\n"
                          "    table: {x_deg: [0], probability: [0]}\n",
                          4, {"elements.turn.table", "one mapping", "'proportional'"}));
  EXPECT_TRUE(
      risk_config_rejects("elements:\n"
                          "  turn:\n"
                          "    table:\n"
                          "      x_deg: [0, 90,\n"
                          "              45]\n"
                          "      probability: [0, 0.1, 0.2]\n",
                          5, {"elements.turn.table.x_deg[2]", "sorted"}));
  EXPECT_TRUE(
      risk_config_rejects("elements:\n  turn: {table: {x_deg: [0, 90], probability: [0]}}\n", 2,
                          {"elements.turn.table.probability", "one probability per point"}));
  EXPECT_TRUE(risk_config_rejects("elements:\n  turn: {table: {x_deg: [], probability: []}}\n", 2,
                                  {"at least one point"}));
  EXPECT_TRUE(
      risk_config_rejects("elements:\n  visibility: {trapezoid: {fall: [2, 1], peak: 0.1}}\n", 2,
                          {"elements.visibility.trapezoid.fall[1]", "at least the start"}));
  EXPECT_TRUE(
      risk_config_rejects("elements:\n"
                          "  visibility:\n"
                          "    trapezoid:\n"
                          "      rise: [0, 2]\n"
                          "      fall: [1, 3]\n"
                          "      peak: 0.1\n",
                          5, {"elements.visibility.trapezoid.fall", "end of 'rise'"}));
  EXPECT_TRUE(risk_config_rejects("elements:\n  visibility:\n    trapezoid: {fall: [1, 2]}\n", 3,
                                  {"elements.visibility.trapezoid.peak", "required"}));
  EXPECT_TRUE(
      risk_config_rejects("elements:\n  tether_length: {proportional: {probability: 0.04}}\n", 2,
                          {"elements.tether_length.proportional.per", "required"}));
  EXPECT_TRUE(risk_config_rejects(
      "elements:\n  tether_length: {proportional: {probability: 0.04, per: 0}}\n", 2,
      {"elements.tether_length.proportional.per", "positive"}));
}

TEST(RiskConfigFile, RefusesEmptyAndMissingFiles) {
  EXPECT_TRUE(risk_config_rejects("", 1, {"holds no risk configuration"}));
  EXPECT_TRUE(risk_config_rejects("# only a comment\n", 1, {"holds no risk configuration"}));
  EXPECT_TRUE(
      risk_config_rejects("elements: {}\n---\nelements: {}\n", 2, {}));  // a second document
  const std::string missing = std::string(TAVA_SOURCE_DIR) + "/config/no-such-risk.yaml";
  try {
    load_risk_config(missing);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), missing);
    EXPECT_EQ(std::string(error.what()).rfind(missing + ":", 0), 0U) << error.what();
  }
}

}  // namespace
}  // namespace tava
