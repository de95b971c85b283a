#include "tava/sim/hover_disturbance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "sim/sim_random.hpp"

namespace tava {

double wander_excursion_95(double wander) {
  // The 95th percentile of chi-squared with three degrees of freedom.
  constexpr double kChiSquared3At95 = 7.814727903;
  return std::sqrt(kChiSquared3At95) * wander;
}

namespace {

using sim_detail::standard_normal;
using sim_detail::uniform01;

// Exponential waiting time of a Poisson process; +infinity when nothing ever arrives.
double waiting_time(double rate, Rng& rng) {
  if (rate <= 0.0) {
    return std::numeric_limits<double>::infinity();
  }
  return -std::log(1.0 - uniform01(rng)) / rate;
}

}  // namespace

double gust_profile(double age, double duration) {
  if (!(age >= 0.0) || age > duration) {
    return 0.0;
  }
  return 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * age / duration));
}

HoverDisturbance::HoverDisturbance(const HoverDisturbanceConfig& config, std::uint64_t seed)
    : config_(config), rng_(seed) {
  if (!(config.wander >= 0.0) || !(config.wander_time > 0.0) || !(config.gust_rate >= 0.0) ||
      !(config.gust_strength >= 0.0) || !(config.gust_duration > 0.0) ||
      !(config.wander_smoothing >= 0.0)) {
    throw std::invalid_argument(
        "hover disturbance: wander, smoothing, gust rate and strength must be >= 0, wander time "
        "and gust duration > 0");
  }
  next_gust_ = waiting_time(config_.gust_rate, rng_);
}

const Vec3& HoverDisturbance::step(double dt) {
  // Exact discretization of dX = -X/tau dt + sigma sqrt(2/tau) dW: stationary std. dev. sigma
  // for any step.
  // The low-pass after it lowers the variance by tau / (tau + smoothing); the process is
  // driven harder by the inverse, so the smoothed wander keeps the standard deviation sigma.
  const double tau = config_.wander_time;
  const double smoothing = config_.wander_smoothing;
  const double decay = std::exp(-dt / tau);
  const double kick =
      config_.wander * std::sqrt((tau + smoothing) / tau) * std::sqrt(1.0 - decay * decay);
  const double follow = smoothing > 0.0 ? 1.0 - std::exp(-dt / smoothing) : 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    wander_[axis] = decay * wander_[axis] + kick * standard_normal(rng_);
    smoothed_[axis] += follow * (wander_[axis] - smoothed_[axis]);
  }
  time_ += dt;
  while (next_gust_ <= time_) {
    const double heading = 2.0 * std::numbers::pi * uniform01(rng_);
    gusts_.push_back({next_gust_, Vec3(std::cos(heading), std::sin(heading), 0.0)});
    next_gust_ += waiting_time(config_.gust_rate, rng_);
  }
  std::erase_if(gusts_,
                [this](const Gust& gust) { return time_ - gust.start > config_.gust_duration; });
  offset_ = smoothed_;
  for (const Gust& gust : gusts_) {
    offset_ += config_.gust_strength * gust_profile(time_ - gust.start, config_.gust_duration) *
               gust.direction;
  }
  return offset_;
}

}  // namespace tava
