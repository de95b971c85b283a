// Seeded random numbers: every randomized algorithm and test takes an explicit seed.
#pragma once

#include <cstdint>
#include <random>

namespace tava {

using Rng = std::mt19937_64;

inline Rng make_rng(std::uint64_t seed) { return Rng(seed); }

}  // namespace tava
