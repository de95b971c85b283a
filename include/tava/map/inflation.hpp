// Inflating obstacles by the UAV's flight tolerance.
#pragma once

#include <cstdint>
#include <vector>

#include "tava/map/grid_geometry.hpp"
#include "tava/map/scalar_field.hpp"
#include "tava/map/voxel_map.hpp"

namespace tava {

// Voxels a body of some radius may not have its centre in.
struct InflatedMask {
  GridGeometry geometry;
  std::vector<std::uint8_t> blocked;  // C order; 1 = obstacle or within the radius of one
  std::size_t blocked_count() const;
};

// Every voxel where a sphere of `radius` metres centred on the voxel centre touches or
// overlaps the cube of an occupied voxel: where the UAV's centre may not be. This is exact for
// the cubes, not the centre-to-centre distance, which would let a sphere of radius 0.3 m sit
// 0.4 m from an obstacle voxel's centre, 0.2 m from its face, on a 0.4 m grid.
// `distance` is the map's distance field (compute_distance_field); it settles most voxels, and
// the rest are tested against the occupied voxels around them. Throws std::invalid_argument on
// a negative or NaN radius or a field that is not on the map's grid.
InflatedMask inflate_obstacles(const VoxelMap& map, const ScalarField& distance, double radius);

// The mask as a voxel map with one object ("inflated obstacles", no tether contact), so that
// rays and line of sight can walk the space the UAV's centre may not enter.
VoxelMap inflated_voxel_map(const InflatedMask& mask);

}  // namespace tava
