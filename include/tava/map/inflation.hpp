// Inflating obstacles by the UAV's flight tolerance.
#pragma once

#include <cstdint>
#include <vector>

#include "tava/map/grid_geometry.hpp"
#include "tava/map/scalar_field.hpp"

namespace tava {

// Voxels a body of some radius may not have its centre in.
struct InflatedMask {
  GridGeometry geometry;
  std::vector<std::uint8_t> blocked;  // C order; 1 = obstacle or within the radius of one
  std::size_t blocked_count() const;
};

// Every voxel whose centre lies within `radius` metres of an occupied voxel centre (distance
// <= radius), obstacles included. Throws std::invalid_argument on a negative radius.
InflatedMask inflate_obstacles(const ScalarField& distance, double radius);

}  // namespace tava
