#include "tava/risk/risk_model.hpp"

#include <algorithm>
#include <array>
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

void require_max_risk(double max_risk) {
  if (!(max_risk > 0.0 && max_risk <= 1.0)) {
    throw std::invalid_argument("RiskModel: max_risk must be a probability in (0, 1]");
  }
}

// The paper profile: per-state constants on the staircase's 0.4 m voxels ([Xiao2020tava: the
// staircase demonstration]), each reproducing a magnitude of the worked examples, as noted. The
// papers publish no constants
// ([Xiao2020risk: elements to probabilities]); [I] marks a choice of ours where nothing is
// published.
RiskConfig paper_profile() {
  RiskConfig config;
  // Clearance, m. [Xiao2020risk: elements to probabilities] and the staircase tables
  // ([Xiao2020tava: the staircase demonstration]) show 0.01–0.04 per state: 0.04 at the inflated
  // obstacles' boundary, falling linearly to 0.01 at 1.2 m (three 0.4 m voxels) [I].
  config.obstacle_distance.mapping =
      TrapezoidMapping{.c = 0.0, .d = 1.2, .peak = 0.04, .base = 0.01};
  // Mean isovist length, m. The staircase tables show 0–0.04: 0.04 at 1 m or less, falling to 0
  // at 3 m (the open centre of a 6 m wide stairwell) [I].
  config.visibility.mapping = TrapezoidMapping{.c = 1.0, .d = 3.0, .peak = 0.04, .base = 0.0};
  // |a_i|, m. The staircase tables give 0.04 for an orthogonal 0.4 m step (and 0.05–0.06 for
  // longer ones); proportional, so a diagonal is √2 (a space diagonal √3) times riskier, as
  // [Xiao2020risk: the risk universe] asks ("at least √2").
  config.action_length.mapping = ProportionalMapping::through(0.04, 0.4);
  // Turn angle, rad. [Xiao2020risk: elements to probabilities]: 0.02 for a 45° and 0.04 for a 90°
  // heading change. The staircase tables print 0.05 for their turns, whose angles are not published
  // (0.05 is a 112.5° turn here); we keep the only published angle-to-risk pair.
  config.turn.mapping = ProportionalMapping::through(0.02, deg_to_rad(45.0));
  // Static + effective tether length, m. The staircase tables rise from 0.01 at take-off to 0.04
  // at the viewpoints, about 5 m of tether from the reel: 0.04 per 5 m, proportional
  // ([Xiao2020risk: elements to probabilities]).
  config.tether_length.mapping = ProportionalMapping::through(0.04, 5.0);
  // Number of tether contacts. Table 3.1: 0.03 per state with one contact; proportional
  // ([Xiao2020risk: elements to probabilities]).
  config.contact_count.mapping = ProportionalMapping::through(0.03, 1.0);
  // Elevation above the active anchor, rad. Not published: the staircase flights used position
  // control to avoid the singularity ([Xiao2020tava: the staircase demonstration]). 0 below 70°,
  // rising to 0.1 at 85° and above [I].
  config.motion_singularity.mapping =
      TrapezoidMapping{.a = deg_to_rad(70.0), .b = deg_to_rad(85.0), .peak = 0.1, .base = 0.0};
  // The staircase's 0.4 m voxels ([Xiao2020tava: the staircase demonstration]), on which the
  // constants above are per state.
  config.calibration_step = 0.4;
  // Prunes only hopeless states: with these magnitudes 19 m of open flight is already 0.998.
  config.max_risk = 0.999;
  return config;
}

constexpr std::array<std::string_view, kRiskProfileCount> kProfileNames = {"field", "paper"};

}  // namespace

ElementConfig& RiskConfig::element(RiskElementKind kind) { return entry_of(*this, kind); }

const ElementConfig& RiskConfig::element(RiskElementKind kind) const {
  return entry_of(*this, kind);
}

std::string_view risk_profile_name(RiskProfile profile) {
  return kProfileNames.at(static_cast<std::size_t>(profile));
}

std::optional<RiskProfile> risk_profile_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kProfileNames.size(); ++i) {
    if (kProfileNames[i] == name) return static_cast<RiskProfile>(i);
  }
  return std::nullopt;
}

RiskConfig risk_profile(RiskProfile profile) {
  switch (profile) {
    case RiskProfile::kField:
      return RiskConfig{};
    case RiskProfile::kPaper:
      return paper_profile();
  }
  throw std::invalid_argument("risk_profile: not a RiskProfile");
}

RiskModel::RiskModel(const RiskConfig& config)
    : calibration_step_(config.calibration_step), max_risk_(config.max_risk) {
  require_calibration_step(calibration_step_);
  require_max_risk(max_risk_);
  for (std::size_t i = 0; i < kRiskElementKindCount; ++i) {
    const auto kind = static_cast<RiskElementKind>(i);
    const ElementConfig& entry = config.element(kind);
    if (entry.enabled) {
      elements_.push_back(make_risk_element(kind, entry.mapping));
    }
  }
  index_categories();
}

RiskModel::RiskModel(std::vector<std::unique_ptr<RiskElement>> elements, double calibration_step,
                     double max_risk)
    : elements_(std::move(elements)), calibration_step_(calibration_step), max_risk_(max_risk) {
  require_calibration_step(calibration_step_);
  require_max_risk(max_risk_);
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
