// Random draws of the simulator, made from the raw 64-bit stream so that a seed gives the same
// flight with every standard library (<random>'s distributions are implementation-defined).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "tava/core/random.hpp"

namespace tava::sim_detail {

// SplitMix64: turns one seed into well-separated seeds for the simulator's streams.
inline std::uint64_t split_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + (stream + 1) * 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in [0, 1), 53 bits.
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Standard normal (Box-Muller, one of the pair).
inline double standard_normal(Rng& rng) {
  const double radius = std::sqrt(-2.0 * std::log(1.0 - uniform01(rng)));  // 1 - u: never log 0
  return radius * std::cos(2.0 * std::numbers::pi * uniform01(rng));
}

}  // namespace tava::sim_detail
