#include "tava/map/inflation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tava {

std::size_t InflatedMask::blocked_count() const {
  return static_cast<std::size_t>(std::count(blocked.begin(), blocked.end(), std::uint8_t{1}));
}

InflatedMask inflate_obstacles(const ScalarField& distance, double radius) {
  if (!(radius >= 0.0)) {
    throw std::invalid_argument("inflate_obstacles: the radius must be zero or more metres");
  }
  // The distances are floats rounded from the exact ones, so compare with the radius rounded
  // the same way: a voxel exactly `radius` away then stays blocked (0.1f > 0.1 in double).
  const float limit = radius < std::numeric_limits<float>::max()
                          ? static_cast<float>(radius)
                          : std::numeric_limits<float>::infinity();
  InflatedMask mask;
  mask.geometry = distance.geometry;
  mask.blocked.resize(distance.values.size());
  std::transform(distance.values.begin(), distance.values.end(), mask.blocked.begin(),
                 [limit](float value) { return static_cast<std::uint8_t>(value <= limit); });
  return mask;
}

}  // namespace tava
