#include "tava/viewpoint/study_simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include "tava/core/angles.hpp"
#include "tava/core/random.hpp"

namespace tava {
namespace {

// The shipped layout's rows (data/viewpoint-study/README.md): equal-area bands of the
// hemisphere, sin(elevation) = 0.2, 0.6 and 0.9.
constexpr double kLowDeg = 11.537;
constexpr double kMidDeg = 36.870;
constexpr double kTopDeg = 64.158;

using AnchorRow = std::pair<double, std::initializer_list<double>>;  // elevation, azimuths (deg)

LatentManifold manifold(std::string region, double value, std::initializer_list<AnchorRow> rows) {
  LatentManifold result{std::move(region), value, {}};
  for (const auto& [elevation, azimuths] : rows) {
    for (const double azimuth : azimuths) {
      result.anchors.push_back({deg_to_rad(elevation), deg_to_rad(azimuth)});
    }
  }
  return result;
}

double angle_between(const LatentDirection& a, double elevation, double azimuth) {
  const double cosine = std::sin(a.elevation) * std::sin(elevation) +
                        std::cos(a.elevation) * std::cos(elevation) * std::cos(a.azimuth - azimuth);
  return std::acos(std::clamp(cosine, -1.0, 1.0));
}

// Distributions of our own on top of the standard engine: the standard's distributions are
// implementation-defined, these give the same numbers from the same seed everywhere.
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : rng_(make_rng(seed)) {}

  // Uniform on [0, 1), from the top 53 bits.
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

  // Uniform on {0, ..., count - 1}, without modulo bias.
  std::size_t index(std::size_t count) {
    const std::uint64_t span = count;
    const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                                std::numeric_limits<std::uint64_t>::max() % span;
    std::uint64_t value = rng_();
    while (value >= limit) value = rng_();
    return static_cast<std::size_t>(value % span);
  }

  // Standard normal by Marsaglia's polar method (no trigonometry).
  double normal() {
    if (spare_) {
      const double value = *spare_;
      spare_.reset();
      return value;
    }
    double u = 0.0;
    double v = 0.0;
    double s = 0.0;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * factor;
    return u * factor;
  }

  // Poisson by Knuth's product of uniforms, in chunks of mean at most 30 (a sum of
  // independent Poisson counts is Poisson), so e^-mean never underflows.
  int poisson(double mean) {
    constexpr double kChunk = 30.0;
    if (!(mean >= 0.0) || mean > 1e6) throw std::invalid_argument("poisson: mean out of range");
    int count = 0;
    for (double left = mean; left > 0.0; left -= kChunk) {
      const double limit = std::exp(-std::min(left, kChunk));
      for (double product = uniform(); product > limit; product *= uniform()) ++count;
    }
    return count;
  }

  template <typename Item>
  void shuffle(std::vector<Item>& items) {
    for (std::size_t i = items.size(); i > 1; --i) std::swap(items[i - 1], items[index(i)]);
  }

 private:
  Rng rng_;
  std::optional<double> spare_;
};

struct Subject {
  double time_scale_s = 0.0;  // this subject's time at a viewpoint of value 0
  double time_per_unit = 0.0;
  double error_rate = 0.0;  // this subject's mean errors at value 0
};

bool has_spread(const std::vector<Trial>& trials) {
  const auto differs = [&](auto value) {
    return std::any_of(trials.begin(), trials.end(),
                       [&](const Trial& t) { return value(t) != value(trials.front()); });
  };
  return differs([](const Trial& t) { return t.time_s; }) &&
         differs([](const Trial& t) { return t.errors; });
}

}  // namespace

std::vector<LatentAffordance> paper_latent_field() {
  const double low = kLowDeg;
  const double mid = kMidDeg;
  const double top = kTopDeg;
  return {
      {"reachability",
       {manifold("front and top", -0.49,
                 {{low, {-30, 0, 30}}, {mid, {-30, 0, 30}}, {top, {-90, -30, 30, 90, 150, 210}}}),
        manifold("back", -0.19, {{low, {150, 180, 210}}, {mid, {150, 180, 210}}}),
        manifold("left side (isolated)", 0.49, {{low, {60, 90, 120}}, {mid, {60, 90, 120}}}),
        manifold("right side (isolated)", 0.60,
                 {{low, {-60, -90, -120}}, {mid, {-60, -90, -120}}})}},
      {"passability",
       {manifold("lower front", -0.46, {{low, {-60, -30, 0, 30, 60}}}),
        manifold("lower back", -0.42, {{low, {120, 150, 180, 210, -120}}}),
        manifold("upper front", -0.38, {{mid, {-60, -30, 0, 30, 60}}, {top, {-30, 30}}}),
        manifold("upper back", -0.30, {{mid, {120, 150, 180, 210, -120}}, {top, {150, 210}}}),
        manifold("band across, left", 0.21, {{low, {90}}, {mid, {90}}, {top, {90}}}),
        manifold("band across, right", 0.46, {{low, {-90}}, {mid, {-90}}, {top, {-90}}})}},
      {"manipulability",
       {manifold("top right", -0.15, {{mid, {-60, -90, -120}}, {top, {-90}}}),
        manifold("top, right of front", -0.04, {{mid, {-30, 0}}, {top, {-30, 30}}}),
        manifold("lower front and right", 0.25, {{low, {-30, 0, 30, -60, -90, -120}}}),
        manifold("lower left and back", 0.36, {{low, {60, 90, 120, 150, 180, 210}}}),
        manifold("top left and back", 0.49,
                 {{mid, {60, 90, 120, 150, 210}}, {top, {90, 150, 210}}}),
        manifold("two disjoint spots: front-left and back", 2.00, {{mid, {30, 180}}})}},
      {"traversability",
       {manifold("upper front", -0.41, {{mid, {-30, 0, 30}}}),
        manifold("upper left", -0.32, {{mid, {60, 90, 120}}}),
        manifold("upper right", -0.31, {{mid, {-60, -90, -120}}}),
        manifold("top, front and sides", -0.27, {{top, {-30, 30, 90, -90}}}),
        manifold("top and upper back", -0.07, {{mid, {150, 180, 210}}, {top, {150, 210}}}),
        manifold("lower front and left", 0.01, {{low, {-30, 0, 30, 60, 90, 120}}}),
        manifold("lower right", 0.18, {{low, {-60, -90, -120}}}),
        manifold("lower back, sides", 1.04, {{low, {150, 210}}}),
        manifold("lower back, centre", 2.60, {{low, {180}}})}},
  };
}

std::vector<std::size_t> latent_membership(const ViewpointTable& viewpoints,
                                           const LatentAffordance& affordance) {
  std::vector<std::size_t> membership;
  for (const Viewpoint& viewpoint : viewpoints.viewpoints) {
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t best = 0;
    for (std::size_t m = 0; m < affordance.manifolds.size(); ++m) {
      for (const LatentDirection& anchor : affordance.manifolds[m].anchors) {
        const double angle = angle_between(anchor, viewpoint.elevation, viewpoint.azimuth);
        if (angle < nearest) {
          nearest = angle;
          best = m;
        }
      }
    }
    if (!std::isfinite(nearest)) {
      throw std::invalid_argument("latent field of " + affordance.affordance + " has no anchors");
    }
    membership.push_back(best);
  }
  return membership;
}

TrialTable simulate_study(const ViewpointTable& viewpoints,
                          const std::vector<LatentAffordance>& latent, int subjects,
                          std::uint64_t seed, const StudySimulationConfig& config) {
  if (subjects < 1) throw std::invalid_argument("simulate_study: needs at least one subject");
  if (latent.empty()) throw std::invalid_argument("simulate_study: no affordances");
  Draws draws(seed);

  // Each affordance's latent value per viewpoint.
  std::vector<std::vector<double>> value_of(latent.size());
  for (std::size_t a = 0; a < latent.size(); ++a) {
    for (const std::size_t m : latent_membership(viewpoints, latent[a])) {
      value_of[a].push_back(latent[a].manifolds[m].value);
    }
  }
  // The groups present, in the file's order, with their viewpoints.
  std::vector<std::vector<std::size_t>> groups;
  std::map<std::string, std::size_t> group_index;
  for (std::size_t i = 0; i < viewpoints.viewpoints.size(); ++i) {
    const auto [where, added] =
        group_index.try_emplace(viewpoints.viewpoints[i].group, groups.size());
    if (added) groups.emplace_back();
    groups[where->second].push_back(i);
  }

  // Block randomization: assigned[a][g][j] is subject j's viewpoint of group g for affordance a.
  std::vector<std::vector<std::vector<std::size_t>>> assigned(
      latent.size(), std::vector<std::vector<std::size_t>>(groups.size()));
  for (std::size_t a = 0; a < latent.size(); ++a) {
    for (std::size_t g = 0; g < groups.size(); ++g) {
      while (assigned[a][g].size() < static_cast<std::size_t>(subjects)) {
        std::vector<std::size_t> block = groups[g];
        draws.shuffle(block);
        assigned[a][g].insert(assigned[a][g].end(), block.begin(), block.end());
      }
    }
  }

  const int width = std::max(2, static_cast<int>(std::to_string(subjects).size()));
  TrialTable result{"simulated", {}};
  for (int j = 0; j < subjects; ++j) {
    const Subject subject{
        config.mean_time_s * std::exp(config.speed_spread * draws.normal()),
        config.time_per_unit * std::exp(config.time_per_unit_spread * draws.normal()),
        config.mean_errors * std::exp(config.error_proneness_spread * draws.normal())};
    const std::string name = fmt::format("s{:0{}d}", j + 1, width);
    std::vector<std::pair<std::size_t, std::size_t>> plan;  // (affordance, viewpoint)
    for (std::size_t a = 0; a < latent.size(); ++a) {
      for (std::size_t g = 0; g < groups.size(); ++g) plan.emplace_back(a, assigned[a][g][j]);
    }
    draws.shuffle(plan);  // the paper randomized the order of tasks and groups

    // A subject whose times or errors happen to be all equal could not be scored (the
    // analysis refuses them), so such a draw is repeated.
    std::vector<Trial> trials;
    constexpr int kMaxAttempts = 1000;
    for (int attempt = 0; attempt < kMaxAttempts && (trials.empty() || !has_spread(trials));
         ++attempt) {
      trials.clear();
      for (const auto& [a, i] : plan) {
        const double value = value_of[a][i];
        const double time_units = value + config.trial_noise * draws.normal();
        double time = subject.time_scale_s *
                      std::max(config.min_time_fraction, 1.0 + subject.time_per_unit * time_units);
        if (draws.uniform() < config.distraction_probability) {
          time *= config.distraction_min_factor +
                  (config.distraction_max_factor - config.distraction_min_factor) * draws.uniform();
        }
        const double error_units = value + config.trial_noise * draws.normal();
        const int errors =
            draws.poisson(subject.error_rate * std::exp(config.errors_per_unit * error_units));
        // Rounded as the file writes it, so the file and the table agree exactly.
        time = std::max(0.01, std::round(time * 100.0) / 100.0);
        trials.push_back({name, latent[a].affordance, i, time, errors, 0});
      }
    }
    if (!has_spread(trials)) {
      throw std::runtime_error("simulate_study: subject " + name +
                               " never had spread in times and errors; check the config");
    }
    result.trials.insert(result.trials.end(), trials.begin(), trials.end());
  }
  for (std::size_t k = 0; k < result.trials.size(); ++k) {
    result.trials[k].line = static_cast<int>(k) + 2;  // as the written file numbers them
  }
  return result;
}

}  // namespace tava
