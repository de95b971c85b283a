#include "tava/risk/risk_element.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

namespace tava {
namespace {

struct KindInfo {
  std::string_view name;
  RiskCategory category;
  bool angle;
};

constexpr std::array<KindInfo, kRiskElementKindCount> kKinds = {{
    {"obstacle_distance", RiskCategory::kLocale, false},
    {"visibility", RiskCategory::kLocale, false},
    {"action_length", RiskCategory::kAction, false},
    {"turn", RiskCategory::kAction, true},
    {"tether_length", RiskCategory::kTraverse, false},
    {"contact_count", RiskCategory::kTraverse, false},
    {"motion_singularity", RiskCategory::kTraverse, true},
}};

const KindInfo& info(RiskElementKind kind) { return kKinds.at(static_cast<std::size_t>(kind)); }

// The history each category needs: s_i for locale, s_{i−2..i} for action.
constexpr std::size_t kLocaleHistory = 1;
constexpr std::size_t kActionHistory = 3;

// An element whose quantity is one field of the last state (locale elements, and traverse
// elements whose quantity the caller computed from the prefix).
template <typename Read>
class LastStateElement final : public RiskElement {
 public:
  LastStateElement(RiskElementKind kind, ProbabilityMapping mapping, Read read)
      : RiskElement(std::string(info(kind).name), info(kind).category, std::move(mapping)),
        read_(read) {}
  std::size_t history() const override { return kLocaleHistory; }
  double quantity(std::span<const RiskState> prefix) const override { return read_(prefix.back()); }

 private:
  Read read_;
};

template <typename Read>
std::unique_ptr<RiskElement> last_state_element(RiskElementKind kind, ProbabilityMapping mapping,
                                                Read read) {
  return std::make_unique<LastStateElement<Read>>(kind, std::move(mapping), read);
}

// |a_i| with a_i = s_i − s_{i−1}; 0 at s_0, where no action led to the state.
class ActionLengthElement final : public RiskElement {
 public:
  explicit ActionLengthElement(ProbabilityMapping mapping)
      : RiskElement(std::string(info(RiskElementKind::kActionLength).name), RiskCategory::kAction,
                    std::move(mapping)) {}
  std::size_t history() const override { return kActionHistory; }
  double quantity(std::span<const RiskState> prefix) const override {
    const std::size_t n = prefix.size();
    return n < 2 ? 0.0 : (prefix[n - 1].position - prefix[n - 2].position).norm();
  }
};

// The angle between a_i and a_{i−1}, in [0, pi]: a heading change, not the norm |a_i − a_{i−1}|
// ([Xiao2020risk: elements to probabilities]: 0.02 for 45° and 0.04 for 90° is linear in the
// angle). 0 before s_2 and when either action is a zero step (no heading).
class TurnElement final : public RiskElement {
 public:
  explicit TurnElement(ProbabilityMapping mapping)
      : RiskElement(std::string(info(RiskElementKind::kTurn).name), RiskCategory::kAction,
                    std::move(mapping)) {}
  std::size_t history() const override { return kActionHistory; }
  double quantity(std::span<const RiskState> prefix) const override {
    const std::size_t n = prefix.size();
    if (n < 3) {
      return 0.0;
    }
    const Vec3 previous = prefix[n - 2].position - prefix[n - 3].position;
    const Vec3 current = prefix[n - 1].position - prefix[n - 2].position;
    const double cross = previous.cross(current).norm();
    const double dot = previous.dot(current);
    // atan2 keeps small and near-pi angles accurate, where acos of a ratio does not.
    return (cross == 0.0 && dot == 0.0) ? 0.0 : std::atan2(cross, dot);
  }
};

}  // namespace

std::string_view category_name(RiskCategory category) {
  switch (category) {
    case RiskCategory::kLocale:
      return "locale";
    case RiskCategory::kAction:
      return "action";
    case RiskCategory::kTraverse:
      return "traverse";
  }
  throw std::invalid_argument("category_name: not a RiskCategory");
}

RiskElement::RiskElement(std::string name, RiskCategory category, ProbabilityMapping mapping)
    : name_(std::move(name)), category_(category), mapping_(std::move(mapping)) {}

double RiskElement::probability(std::span<const RiskState> prefix) const {
  if (prefix.empty()) {
    throw std::invalid_argument("risk element '" + name_ + "': the prefix holds no state");
  }
  const double value = quantity(prefix);
  if (std::isnan(value)) {
    throw std::invalid_argument("risk element '" + name_ + "': the quantity is NaN");
  }
  const double risk = mapping_(value);
  if (category_ == RiskCategory::kAction) {
    return risk;
  }
  const double exposure = prefix.back().exposure;
  if (!(exposure > 0.0 && std::isfinite(exposure))) {
    throw std::invalid_argument("risk element '" + name_ +
                                "': the state's exposure must be finite and positive");
  }
  if (exposure == 1.0 || risk == 0.0 || risk == 1.0) {
    return risk;  // compounding cannot change these
  }
  // 1 − (1 − r)^exposure, accurate for small r.
  return -std::expm1(exposure * std::log1p(-risk));
}

std::string_view element_name(RiskElementKind kind) { return info(kind).name; }

std::optional<RiskElementKind> element_kind_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kKinds.size(); ++i) {
    if (kKinds[i].name == name) {
      return static_cast<RiskElementKind>(i);
    }
  }
  return std::nullopt;
}

RiskCategory element_category(RiskElementKind kind) { return info(kind).category; }

bool element_quantity_is_angle(RiskElementKind kind) { return info(kind).angle; }

std::unique_ptr<RiskElement> make_risk_element(RiskElementKind kind, ProbabilityMapping mapping) {
  switch (kind) {
    case RiskElementKind::kObstacleDistance:
      return last_state_element(kind, std::move(mapping),
                                [](const RiskState& state) { return state.clearance; });
    case RiskElementKind::kVisibility:
      return last_state_element(kind, std::move(mapping),
                                [](const RiskState& state) { return state.visibility; });
    case RiskElementKind::kActionLength:
      return std::make_unique<ActionLengthElement>(std::move(mapping));
    case RiskElementKind::kTurn:
      return std::make_unique<TurnElement>(std::move(mapping));
    case RiskElementKind::kTetherLength:
      return last_state_element(kind, std::move(mapping),
                                [](const RiskState& state) { return state.tether_length; });
    case RiskElementKind::kContactCount:
      return last_state_element(kind, std::move(mapping), [](const RiskState& state) {
        return static_cast<double>(state.contact_count);
      });
    case RiskElementKind::kMotionSingularity:
      return last_state_element(kind, std::move(mapping),
                                [](const RiskState& state) { return state.anchor_elevation; });
  }
  throw std::invalid_argument("make_risk_element: not a RiskElementKind");
}

}  // namespace tava
