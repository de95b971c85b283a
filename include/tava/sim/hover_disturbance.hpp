// The hover disturbance of the simulated UAV: a low-passed Ornstein-Uhlenbeck wander per axis and
// raised-cosine gusts in random horizontal directions, arriving as a Poisson process.
#pragma once

#include <cstdint>
#include <vector>

#include "tava/core/random.hpp"
#include "tava/core/types.hpp"

namespace tava {

struct HoverDisturbanceConfig {
  double wander = 0.1;            // stationary std. dev. of the wander per axis, metres
  double wander_time = 1.5;       // its correlation time, seconds
  double wander_smoothing = 0.5;  // low-pass time constant that makes the wander a smooth
                                  // path (a body, not a random walk), seconds; 0: none
  double gust_rate = 0.0;         // gusts per second; 0: none
  double gust_strength = 0.3;     // peak displacement of one gust, metres
  double gust_duration = 1.0;     // seconds
};

// How far the wander strays from its mean 95 % of the time, metres: the 95th percentile of the
// length of a Gaussian vector of per-axis deviation `wander`, sqrt(chi-squared_3(0.95)) = 2.795
// times `wander` (0.28 m at the default). The flight tolerance leaves at least this beside the
// airframe, or a plan that passes an obstacle at the tolerance lets the hover touch it.
double wander_excursion_95(double wander);

// The offset of the UAV from where its controller holds it. Starts at zero wander (the UAV on
// its platform), so a flight does not begin with a jump.
class HoverDisturbance {
 public:
  // Throws std::invalid_argument on a negative wander, rate or strength, or a non-positive
  // wander time or gust duration.
  HoverDisturbance(const HoverDisturbanceConfig& config, std::uint64_t seed);

  // Advances the disturbance by `dt` seconds; returns the new offset (wander plus gusts).
  const Vec3& step(double dt);
  const Vec3& offset() const { return offset_; }
  std::size_t active_gusts() const { return gusts_.size(); }

 private:
  struct Gust {
    double start = 0.0;             // seconds
    Vec3 direction = Vec3::Zero();  // horizontal unit vector
  };

  HoverDisturbanceConfig config_;
  Rng rng_;
  double time_ = 0.0;
  double next_gust_ = 0.0;
  Vec3 wander_ = Vec3::Zero();    // the Ornstein-Uhlenbeck process
  Vec3 smoothed_ = Vec3::Zero();  // the wander after the low-pass
  Vec3 offset_ = Vec3::Zero();
  std::vector<Gust> gusts_;
};

// The raised-cosine pulse of a gust, 0 at both ends and 1 mid-way; 0 outside [0, duration].
double gust_profile(double age, double duration);

}  // namespace tava
