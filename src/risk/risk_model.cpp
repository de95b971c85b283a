#include "tava/risk/risk_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace tava {
namespace {

std::size_t category_index(RiskCategory category) { return static_cast<std::size_t>(category); }

// The entry of `kind` in a RiskConfig, const or not.
template <typename Config>
auto& entry_of(Config& config, RiskElementKind kind) {
  switch (kind) {
    case RiskElementKind::kObstacleDistance:
      return config.obstacle_distance;
    case RiskElementKind::kVisibility:
      return config.visibility;
    case RiskElementKind::kActionLength:
      return config.action_length;
    case RiskElementKind::kTurn:
      return config.turn;
    case RiskElementKind::kTetherLength:
      return config.tether_length;
    case RiskElementKind::kContactCount:
      return config.contact_count;
    case RiskElementKind::kMotionSingularity:
      return config.motion_singularity;
  }
  throw std::invalid_argument("RiskConfig::element: not a RiskElementKind");
}

void require_calibration_step(double step) {
  if (!(step > 0.0 && std::isfinite(step))) {
    throw std::invalid_argument("RiskModel: the calibration step must be finite and positive");
  }
}

}  // namespace

ElementConfig& RiskConfig::element(RiskElementKind kind) { return entry_of(*this, kind); }

const ElementConfig& RiskConfig::element(RiskElementKind kind) const {
  return entry_of(*this, kind);
}

RiskModel::RiskModel(const RiskConfig& config) : calibration_step_(config.calibration_step) {
  require_calibration_step(calibration_step_);
  for (std::size_t i = 0; i < kRiskElementKindCount; ++i) {
    const auto kind = static_cast<RiskElementKind>(i);
    const ElementConfig& entry = config.element(kind);
    if (entry.enabled) {
      elements_.push_back(make_risk_element(kind, entry.mapping));
    }
  }
  index_categories();
}

RiskModel::RiskModel(std::vector<std::unique_ptr<RiskElement>> elements, double calibration_step)
    : elements_(std::move(elements)), calibration_step_(calibration_step) {
  require_calibration_step(calibration_step_);
  if (std::any_of(elements_.begin(), elements_.end(), [](const auto& e) { return !e; })) {
    throw std::invalid_argument("RiskModel: an element is null");
  }
  index_categories();
}

void RiskModel::index_categories() {
  for (std::size_t i = 0; i < elements_.size(); ++i) {
    by_category_.at(category_index(elements_[i]->category())).push_back(i);
  }
}

std::vector<std::string> RiskModel::element_names() const {
  std::vector<std::string> names;
  names.reserve(elements_.size());
  for (const auto& element : elements_) {
    names.push_back(element->name());
  }
  return names;
}

const std::vector<std::size_t>& RiskModel::elements_in(RiskCategory category) const {
  return by_category_.at(category_index(category));
}

std::size_t RiskModel::history(RiskCategory category) const {
  std::size_t longest = 0;
  for (const std::size_t index : elements_in(category)) {
    longest = std::max(longest, elements_[index]->history());
  }
  return longest;
}

double RiskModel::log_survival(std::span<const RiskState> prefix, RiskCategory category) const {
  double sum = 0.0;
  for (const std::size_t index : elements_in(category)) {
    sum += std::log1p(-elements_[index]->probability(prefix));
  }
  return sum;
}

}  // namespace tava
