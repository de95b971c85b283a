#include "tava/risk/risk_element.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "tava/core/angles.hpp"
#include "tava/core/random.hpp"
#include "tava/risk/risk_model.hpp"

namespace tava {
namespace {

constexpr double kVoxel =
    0.4;  // the staircase's voxel edge ([Xiao2020tava: the staircase demonstration])

// The paper profile's element: these tests check the worked examples' magnitudes per 0.4 m state.
std::unique_ptr<RiskElement> paper_element(RiskElementKind kind) {
  return make_risk_element(kind, risk_profile(RiskProfile::kPaper).element(kind).mapping);
}

// States at the given voxel offsets (in voxels) from the origin.
std::vector<RiskState> path_through(const std::vector<Vec3>& voxels) {
  std::vector<RiskState> path;
  for (const Vec3& voxel : voxels) {
    RiskState state;
    state.position = kVoxel * voxel;
    path.push_back(state);
  }
  return path;
}

TEST(RiskElementKinds, NamesCategoriesAndUnits) {
  const std::vector<std::string> names = {
      "obstacle_distance", "visibility",    "action_length",     "turn",
      "tether_length",     "contact_count", "motion_singularity"};
  ASSERT_EQ(names.size(), kRiskElementKindCount);
  for (std::size_t i = 0; i < kRiskElementKindCount; ++i) {
    const auto kind = static_cast<RiskElementKind>(i);
    EXPECT_EQ(element_name(kind), names[i]);
    EXPECT_EQ(element_kind_from_name(names[i]), kind);
    const auto element = paper_element(kind);
    EXPECT_EQ(element->name(), names[i]);
    EXPECT_EQ(element->category(), element_category(kind));
  }
  EXPECT_FALSE(element_kind_from_name("distance").has_value());
  EXPECT_EQ(element_category(RiskElementKind::kObstacleDistance), RiskCategory::kLocale);
  EXPECT_EQ(element_category(RiskElementKind::kVisibility), RiskCategory::kLocale);
  EXPECT_EQ(element_category(RiskElementKind::kActionLength), RiskCategory::kAction);
  EXPECT_EQ(element_category(RiskElementKind::kTurn), RiskCategory::kAction);
  EXPECT_EQ(element_category(RiskElementKind::kTetherLength), RiskCategory::kTraverse);
  EXPECT_EQ(element_category(RiskElementKind::kContactCount), RiskCategory::kTraverse);
  EXPECT_EQ(element_category(RiskElementKind::kMotionSingularity), RiskCategory::kTraverse);
  EXPECT_TRUE(element_quantity_is_angle(RiskElementKind::kTurn));
  EXPECT_TRUE(element_quantity_is_angle(RiskElementKind::kMotionSingularity));
  EXPECT_FALSE(element_quantity_is_angle(RiskElementKind::kActionLength));
  EXPECT_EQ(category_name(RiskCategory::kAction), "action");
  // History: locale elements read s_i, action elements s_{i−2..i}; the built-in traverse
  // elements read the tether quantities the caller stored in s_i.
  EXPECT_EQ(paper_element(RiskElementKind::kVisibility)->history(), 1U);
  EXPECT_EQ(paper_element(RiskElementKind::kActionLength)->history(), 3U);
  EXPECT_EQ(paper_element(RiskElementKind::kTurn)->history(), 3U);
  EXPECT_EQ(paper_element(RiskElementKind::kContactCount)->history(), 1U);
}

TEST(ActionLengthElement, DiagonalStepsAreAtLeastSqrt2TimesRiskier) {
  const auto element = paper_element(RiskElementKind::kActionLength);
  const auto orthogonal = path_through({{0, 0, 0}, {1, 0, 0}});
  const auto face_diagonal = path_through({{0, 0, 0}, {1, 1, 0}});
  const auto space_diagonal = path_through({{0, 0, 0}, {1, 1, 1}});
  const double r_orthogonal = element->probability(orthogonal);
  EXPECT_NEAR(
      r_orthogonal, 0.04,
      1e-15);  // the staircase tables' 0.4 m step ([Xiao2020tava: the staircase demonstration])
  EXPECT_GE(element->probability(face_diagonal), std::sqrt(2.0) * r_orthogonal - 1e-15);
  EXPECT_GE(element->probability(space_diagonal), std::sqrt(3.0) * r_orthogonal - 1e-15);
  EXPECT_NEAR(element->probability(face_diagonal), 0.0566, 1e-4);  // printed as .06
  // No action led to s_0.
  EXPECT_EQ(element->probability(path_through({{3, 2, 1}})), 0.0);
  EXPECT_EQ(element->quantity(path_through({{3, 2, 1}})), 0.0);
  EXPECT_NEAR(element->quantity(space_diagonal), kVoxel * std::sqrt(3.0), 1e-15);
}

TEST(TurnElement, IsLinearInTheHeadingChange) {
  const auto element = paper_element(RiskElementKind::kTurn);
  const auto straight = path_through({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  const auto turn_45 = path_through({{0, 0, 0}, {1, 0, 0}, {2, 1, 0}});
  const auto turn_90 = path_through({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  const auto turn_90_up = path_through({{0, 0, 0}, {1, 0, 0}, {1, 0, 1}});
  const auto reversal = path_through({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}});
  EXPECT_EQ(element->probability(straight), 0.0);
  EXPECT_NEAR(element->quantity(turn_45), std::numbers::pi / 4, 1e-15);
  EXPECT_NEAR(element->probability(turn_45), 0.02,
              1e-15);  // [Xiao2020risk: elements to probabilities]
  EXPECT_NEAR(element->probability(turn_90), 0.04,
              1e-15);  // [Xiao2020risk: elements to probabilities]
  EXPECT_NEAR(element->probability(turn_90), 2.0 * element->probability(turn_45), 1e-15);
  EXPECT_NEAR(element->probability(turn_90_up), element->probability(turn_90), 1e-15);
  EXPECT_NEAR(element->quantity(reversal), std::numbers::pi, 1e-15);
  EXPECT_NEAR(element->probability(reversal), 0.08, 1e-15);
  // The turn depends on directions, not on step lengths.
  const auto long_then_short = path_through({{0, 0, 0}, {3, 0, 0}, {3, 1, 0}});
  EXPECT_NEAR(element->quantity(long_then_short), std::numbers::pi / 2, 1e-15);
  // Fewer than three states, or a zero step: no heading to change.
  EXPECT_EQ(element->quantity(path_through({{0, 0, 0}, {1, 0, 0}})), 0.0);
  EXPECT_EQ(element->quantity(path_through({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}})), 0.0);
  // Only the last three states matter.
  const auto longer = path_through({{5, 5, 5}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  EXPECT_EQ(element->quantity(longer), element->quantity(turn_90));
}

TEST(TurnElement, MatchesTheArccosineOnRandomActions) {
  Rng rng = make_rng(45);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto element = paper_element(RiskElementKind::kTurn);
  for (int trial = 0; trial < 1000; ++trial) {
    std::vector<RiskState> path(3);
    for (RiskState& state : path) {
      state.position = Vec3(normal(rng), normal(rng), normal(rng));
    }
    const Vec3 previous = path[1].position - path[0].position;
    const Vec3 current = path[2].position - path[1].position;
    const double cosine = previous.dot(current) / (previous.norm() * current.norm());
    EXPECT_NEAR(element->quantity(path), std::acos(std::clamp(cosine, -1.0, 1.0)), 1e-7);
  }
}

TEST(LocaleElements, DistanceAndVisibilityFollowThePaperProfile) {
  const auto distance = paper_element(RiskElementKind::kObstacleDistance);
  const auto visibility = paper_element(RiskElementKind::kVisibility);
  std::vector<RiskState> state(1);
  state[0].clearance = 0.0;
  EXPECT_EQ(distance->probability(state), 0.04);  // at the inflated boundary
  state[0].clearance = -0.1;
  EXPECT_EQ(distance->probability(state), 0.04);  // inside it
  state[0].clearance = 0.6;
  EXPECT_NEAR(distance->probability(state), 0.025, 1e-15);
  state[0].clearance = std::numeric_limits<double>::infinity();
  EXPECT_EQ(distance->probability(state), 0.01);  // open space keeps the tables' floor
  state[0].visibility = 0.5;
  EXPECT_EQ(visibility->probability(state), 0.04);
  state[0].visibility = 2.0;
  EXPECT_NEAR(visibility->probability(state), 0.02, 1e-15);
  state[0].visibility = 10.0;
  EXPECT_EQ(visibility->probability(state), 0.0);
  // Closer is never safer, less visibility never safer.
  double last_distance_risk = 1.0;
  double last_visibility_risk = 1.0;
  for (double x = -1.0; x < 5.0; x += 0.05) {
    state[0].clearance = x;
    state[0].visibility = x;
    EXPECT_LE(distance->probability(state), last_distance_risk);
    EXPECT_LE(visibility->probability(state), last_visibility_risk);
    last_distance_risk = distance->probability(state);
    last_visibility_risk = visibility->probability(state);
  }
}

TEST(TraverseElements, TetherAndContactsAreProportional) {
  const auto tether = paper_element(RiskElementKind::kTetherLength);
  const auto contacts = paper_element(RiskElementKind::kContactCount);
  std::vector<RiskState> state(1);
  state[0].tether_length = 5.0;
  EXPECT_NEAR(tether->probability(state), 0.04, 1e-15);
  state[0].tether_length = 1.25;
  EXPECT_NEAR(tether->probability(state), 0.01, 1e-15);
  for (int count = 0; count <= 5; ++count) {
    state[0].contact_count = count;
    EXPECT_NEAR(contacts->probability(state), 0.03 * count, 1e-15);  // Table 3.1
  }
}

TEST(MotionSingularityElement, IsHighNearTheZenith) {
  const auto singularity = paper_element(RiskElementKind::kMotionSingularity);
  std::vector<RiskState> state(1);
  const auto at = [&](double elevation_deg) {
    state[0].anchor_elevation = deg_to_rad(elevation_deg);
    return singularity->probability(state);
  };
  EXPECT_EQ(at(0.0), 0.0);
  EXPECT_EQ(at(45.0), 0.0);
  EXPECT_EQ(at(-89.0), 0.0);  // straight below the anchor: no azimuth control problem modelled
  EXPECT_EQ(at(70.0), 0.0);
  EXPECT_NEAR(at(77.5), 0.05, 1e-12);
  EXPECT_EQ(at(85.0), 0.1);
  EXPECT_EQ(at(89.0), 0.1);
  EXPECT_EQ(at(90.0), 0.1);
  EXPECT_GT(at(89.0), 5.0 * (at(45.0) + 0.01));
}

TEST(RiskElement, RefusesEmptyPrefixesAndNaN) {
  const auto distance = paper_element(RiskElementKind::kObstacleDistance);
  EXPECT_THROW(distance->probability(std::span<const RiskState>{}), std::invalid_argument);
  std::vector<RiskState> state(1);
  state[0].clearance = std::nan("");
  try {
    distance->probability(state);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("obstacle_distance"), std::string::npos);
  }
}

TEST(RiskElement, ExposureCompoundsLocaleAndTraverseRisksOnly) {
  // Four states of a 0.1 m grid stand for one calibrated 0.4 m state: their risks compound
  // to the calibrated one, 1 - (1 - r_quarter)^4 = r.
  std::vector<RiskState> state(1);
  state[0].clearance = 0.3;
  state[0].tether_length = 3.0;
  state[0].contact_count = 1;
  for (const RiskElementKind kind :
       {RiskElementKind::kObstacleDistance, RiskElementKind::kTetherLength,
        RiskElementKind::kContactCount}) {
    const auto element = paper_element(kind);
    state[0].exposure = 1.0;
    const double calibrated = element->probability(state);
    ASSERT_GT(calibrated, 0.0) << element->name();
    state[0].exposure = 0.25;
    const double quarter = element->probability(state);
    EXPECT_LT(quarter, calibrated) << element->name();
    EXPECT_NEAR(1.0 - std::pow(1.0 - quarter, 4.0), calibrated, 1e-15) << element->name();
  }
  // Action elements already scale with the step: exposure leaves them alone.
  const auto length = paper_element(RiskElementKind::kActionLength);
  std::vector<RiskState> step = path_through({Vec3(0, 0, 0), Vec3(1, 0, 0)});
  const double before = length->probability(step);
  step[1].exposure = 0.25;
  EXPECT_EQ(length->probability(step), before);
  // A certain failure stays certain; a bad exposure is refused, naming the element.
  state[0].contact_count = 2;
  state[0].exposure = 0.25;
  EXPECT_EQ(
      make_risk_element(RiskElementKind::kContactCount, ProportionalMapping::through(0.5, 1.0))
          ->probability(state),
      1.0);
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    state[0].exposure = bad;
    EXPECT_THROW(paper_element(RiskElementKind::kTetherLength)->probability(state),
                 std::invalid_argument)
        << bad;
  }
}

TEST(RiskElement, TrailingWindowGivesTheSameProbability) {
  // A planner passes only the last history() states; the answer must not change.
  Rng rng = make_rng(11);
  std::uniform_int_distribution<int> step(-1, 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<RiskState> path(1);
  for (int i = 1; i < 60; ++i) {
    RiskState state;
    state.position = path.back().position + kVoxel * Vec3(step(rng), step(rng), step(rng));
    state.clearance = 2.0 * unit(rng) - 0.2;
    state.visibility = 5.0 * unit(rng);
    state.tether_length = 10.0 * unit(rng);
    state.contact_count = step(rng) + 1;
    state.anchor_elevation = 1.6 * unit(rng);
    path.push_back(state);
  }
  for (std::size_t i = 0; i < kRiskElementKindCount; ++i) {
    const auto element = paper_element(static_cast<RiskElementKind>(i));
    for (std::size_t n = 1; n <= path.size(); ++n) {
      const std::span<const RiskState> prefix(path.data(), n);
      const std::size_t window = std::min(element->history(), n);
      EXPECT_EQ(element->probability(prefix), element->probability(prefix.last(window)));
    }
  }
}

}  // namespace
}  // namespace tava
